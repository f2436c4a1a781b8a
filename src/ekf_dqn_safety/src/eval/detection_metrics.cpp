#include "ekf_dqn_safety/detection_metrics.h"

#include <algorithm>
#include <numeric>

namespace ekf_dqn_safety {

double iou(const cv::Rect2d& a, const cv::Rect2d& b) {
  const double inter = (a & b).area();
  const double uni = a.area() + b.area() - inter;
  return uni > 0.0 ? inter / uni : 0.0;
}

BoxMatching matchBoxes(const std::vector<cv::Rect2d>& truth, const std::vector<PersonBox>& found,
                       double min_iou) {
  BoxMatching m;
  m.truth_to_found.assign(truth.size(), -1);
  std::vector<int> order(found.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(),
                   [&](int a, int b) { return found[a].score > found[b].score; });
  for (int d : order) {
    int best = -1;
    double best_iou = min_iou;
    for (std::size_t t = 0; t < truth.size(); ++t) {
      if (m.truth_to_found[t] >= 0) continue;
      const double o = iou(truth[t], found[d].box);
      if (o >= best_iou) best = static_cast<int>(t), best_iou = o;
    }
    if (best >= 0) {
      m.truth_to_found[best] = d;
      ++m.true_positives;
    } else {
      ++m.false_positives;
    }
  }
  m.false_negatives = static_cast<int>(truth.size()) - m.true_positives;
  return m;
}

}  // namespace ekf_dqn_safety

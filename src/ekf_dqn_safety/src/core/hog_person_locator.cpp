#include "ekf_dqn_safety/hog_person_locator.h"

#include <algorithm>

#include <opencv2/imgproc.hpp>

namespace ekf_dqn_safety {

HogPersonLocator::HogPersonLocator(HogConfig config, CameraGeometry camera)
    : BoxPersonLocator(camera), config_(config) {
  hog_.setSVMDetector(cv::HOGDescriptor::getDefaultPeopleDetector());
}

std::vector<PersonBox> HogPersonLocator::detect(const cv::Mat& bgr) {
  cv::Mat img = bgr;
  double to_frame = 1.0;
  if (config_.scan_width > 0 && config_.scan_width != bgr.cols) {
    to_frame = static_cast<double>(bgr.cols) / config_.scan_width;
    cv::resize(bgr, img, cv::Size(config_.scan_width, cvRound(bgr.rows / to_frame)), 0, 0,
               cv::INTER_AREA);
  }
  // OpenCV's scan reads past an image smaller than its window (and crashes on it): enlarge
  // such an image until the window fits, so a person filling a small frame can be found.
  const double grow = std::max(static_cast<double>(hog_.winSize.width) / img.cols,
                               static_cast<double>(hog_.winSize.height) / img.rows);
  if (grow > 1.0) {
    const cv::Size size(std::max(hog_.winSize.width, cvCeil(img.cols * grow)),
                        std::max(hog_.winSize.height, cvCeil(img.rows * grow)));
    to_frame *= static_cast<double>(img.cols) / size.width;
    cv::Mat big;
    cv::resize(img, big, size, 0, 0, cv::INTER_LINEAR);
    img = big;
  }
  std::vector<cv::Rect> found;
  std::vector<double> margins;
  hog_.detectMultiScale(img, found, margins, config_.hit_threshold,
                        cv::Size(config_.stride, config_.stride), cv::Size(0, 0), config_.scale);
  const cv::Rect2d frame(0, 0, bgr.cols, bgr.rows);
  std::vector<PersonBox> boxes;
  for (std::size_t i = 0; i < found.size(); ++i) {
    const double m = std::max(0.0, margins[i]);
    const double score = m / (m + config_.score_margin);
    if (score < config_.score_threshold) continue;
    const double w = found[i].width * to_frame, h = found[i].height * to_frame;
    const cv::Rect2d box(found[i].x * to_frame + config_.inset_x * w,
                         found[i].y * to_frame + config_.inset_y * h,
                         (1.0 - 2.0 * config_.inset_x) * w, (1.0 - 2.0 * config_.inset_y) * h);
    const cv::Rect2d clipped = box & frame;
    if (clipped.area() > 0) boxes.push_back({clipped, score});
  }
  return boxes;
}

std::string HogPersonLocator::name() const {
  return "hog:default_people@" +
         (config_.scan_width > 0 ? std::to_string(config_.scan_width) : std::string("full"));
}

}  // namespace ekf_dqn_safety

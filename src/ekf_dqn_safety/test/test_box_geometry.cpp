// The box-to-point step and the box matching, on small synthetic frames.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "ekf_dqn_safety/box_person_locator.h"
#include "ekf_dqn_safety/detection_metrics.h"

using namespace ekf_dqn_safety;

namespace {

struct Frame {
  cv::Mat rgb, depth;
  FrameView view() const {
    FrameView v;
    v.width = rgb.cols;
    v.height = rgb.rows;
    v.rgb_encoding = "rgb8";
    v.depth_encoding = "32FC1";
    v.rgb = rgb.ptr<std::uint8_t>();
    v.rgb_step = rgb.step;
    v.depth = depth.ptr<float>();
    v.depth_step = depth.step;
    return v;
  }
};

Frame frame(int w, int h, float d) {
  return {cv::Mat(h, w, CV_8UC3, cv::Scalar::all(90)), cv::Mat(h, w, CV_32F, cv::Scalar(d))};
}

// A detector that returns fixed boxes, to test BoxPersonLocator::locate alone.
class FixedBoxes : public BoxPersonLocator {
 public:
  FixedBoxes(std::vector<PersonBox> boxes, CameraGeometry g)
      : BoxPersonLocator(g), boxes_(std::move(boxes)) {}
  std::vector<PersonBox> detect(const cv::Mat&) override { return boxes_; }
  std::string name() const override { return "fixed"; }

 private:
  std::vector<PersonBox> boxes_;
};

}  // namespace

TEST(FrameProblemAnySize, TakesAnySizeButChecksEncodingsAndDepth) {
  Frame f = frame(640, 480, 2.0f);
  EXPECT_FALSE(frameProblem(f.view()));
  FrameView bad = f.view();
  bad.rgb_encoding = "bgr8";
  EXPECT_NE(frameProblem(bad)->find("bgr8"), std::string::npos);
  f.depth.setTo(std::numeric_limits<float>::quiet_NaN());
  EXPECT_EQ(*frameProblem(f.view()), "no valid depth pixel");
  FrameView empty;
  empty.rgb_encoding = "rgb8";
  empty.depth_encoding = "32FC1";
  EXPECT_TRUE(frameProblem(empty));
}

TEST(BoxDepth, MedianOfTheCentralPartIgnoresBackgroundAndHoles) {
  Frame f = frame(100, 80, 6.0f);
  const cv::Rect2d box(20, 10, 40, 60);
  // The person fills the middle of the box; background and a hole cover its corners, and
  // a few stray readings fall inside the central part too.
  f.depth(cv::Rect(28, 20, 24, 40)).setTo(2.5f);
  f.depth(cv::Rect(20, 10, 6, 6)).setTo(std::numeric_limits<float>::quiet_NaN());
  f.depth.at<float>(40, 40) = 0.3f;
  f.depth.at<float>(41, 40) = std::numeric_limits<float>::infinity();
  ASSERT_TRUE(boxDepth(f.view(), box));
  EXPECT_FLOAT_EQ(*boxDepth(f.view(), box), 2.5f);
  f.depth.setTo(std::numeric_limits<float>::quiet_NaN());
  EXPECT_FALSE(boxDepth(f.view(), box));
  // A box partly outside the frame reads what lies inside.
  Frame g = frame(50, 50, 4.0f);
  EXPECT_FLOAT_EQ(*boxDepth(g.view(), cv::Rect2d(40, -10, 30, 30)), 4.0f);
}

TEST(BoxPersonLocator, CentreColumnAndDepthGiveThePoint) {
  Frame f = frame(640, 480, 3.0f);
  f.depth(cv::Rect(0, 0, 320, 480)).setTo(std::numeric_limits<float>::quiet_NaN());
  const CameraGeometry g = CameraGeometry::fromFov(60.0, 640, 0.1, 0.0);
  // A box on the right half (valid depth) and one on the left (no depth: no point).
  FixedBoxes loc({{cv::Rect2d(400, 100, 100, 300), 0.9}, {cv::Rect2d(50, 100, 100, 300), 0.8}}, g);
  const std::vector<PersonPoint> points = loc.locate(f.view());
  ASSERT_EQ(points.size(), 1u);
  EXPECT_NEAR(points[0].x, 3.1, 1e-12);
  EXPECT_NEAR(std::atan2(points[0].y, points[0].x - 0.1), g.bearing(449.5), 1e-12);
  EXPECT_LT(points[0].y, 0.0);  // right of the image centre is to the robot's right
  EXPECT_DOUBLE_EQ(points[0].confidence, 0.9);
}

TEST(DetectionMetrics, IouAndGreedyMatching) {
  EXPECT_DOUBLE_EQ(iou(cv::Rect2d(0, 0, 10, 10), cv::Rect2d(0, 0, 10, 10)), 1.0);
  EXPECT_DOUBLE_EQ(iou(cv::Rect2d(0, 0, 10, 10), cv::Rect2d(20, 0, 10, 10)), 0.0);
  EXPECT_NEAR(iou(cv::Rect2d(0, 0, 10, 10), cv::Rect2d(5, 0, 10, 10)), 50.0 / 150.0, 1e-12);
  const std::vector<cv::Rect2d> truth = {cv::Rect2d(0, 0, 10, 20), cv::Rect2d(50, 0, 10, 20)};
  // Two detections on the first person: the higher score takes it, the other is a false
  // positive; the second person is missed.
  const BoxMatching m =
      matchBoxes(truth, {{cv::Rect2d(1, 0, 10, 20), 0.6}, {cv::Rect2d(0, 1, 10, 20), 0.9}}, 0.5);
  EXPECT_EQ(m.truth_to_found[0], 1);
  EXPECT_EQ(m.truth_to_found[1], -1);
  EXPECT_EQ(m.true_positives, 1);
  EXPECT_EQ(m.false_positives, 1);
  EXPECT_EQ(m.false_negatives, 1);
}

// The box detectors on hand-annotated real photos (test/fixtures/people_frames.yaml), each
// paired with a synthetic depth image so the whole locate() path runs.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>

#include "ekf_dqn_safety/annotated_frames.h"
#include "ekf_dqn_safety/detection_metrics.h"
#include "ekf_dqn_safety/hog_person_locator.h"
#include "ekf_dqn_safety/ssd_person_locator.h"

using namespace ekf_dqn_safety;

namespace {

const std::vector<AnnotatedFrame>& frames() {
  static const std::vector<AnnotatedFrame> f =
      loadAnnotatedFrames(std::string(FIXTURES) + "/people_frames.yaml");
  return f;
}

CameraGeometry cameraFor(const AnnotatedFrame& f) {
  return CameraGeometry::fromFov(60.0, f.rgb.cols, 0.10, 0.02);
}

bool centreInside(const cv::Rect2d& found, const cv::Rect2d& truth) {
  return truth.contains(cv::Point2d(found.x + found.width / 2, found.y + found.height / 2));
}

// Every annotated person at least min_height_fraction of the frame tall has a detection
// that overlaps it (IoU >= 0.5) or whose centre lies inside it.
void expectTallPeopleFound(BoxPersonLocator& loc, double min_height_fraction) {
  int tall = 0;
  for (const AnnotatedFrame& f : frames()) {
    const std::vector<PersonBox> found = loc.detect(bgrImage(frameView(f)));
    for (const AnnotatedPerson& p : f.people) {
      if (p.box.height < min_height_fraction * f.rgb.rows) continue;
      ++tall;
      bool hit = false;
      for (const PersonBox& b : found)
        hit = hit || iou(b.box, p.box) >= 0.5 || centreInside(b.box, p.box);
      EXPECT_TRUE(hit) << loc.name() << " misses the person at " << p.box << " in " << f.name;
    }
  }
  EXPECT_GE(tall, 10) << "the fixture lost its tall people";
}

SsdPersonLocator ssdFor(const AnnotatedFrame& f) {
  return SsdPersonLocator(defaultSsdConfig(MODEL_DIR), cameraFor(f));
}

}  // namespace

TEST(AnnotatedFrames, LoadWithPeopleAndEmptyFrames) {
  int with = 0, without = 0;
  for (const AnnotatedFrame& f : frames()) {
    ASSERT_FALSE(frameProblem(frameView(f))) << f.name << ": " << *frameProblem(frameView(f));
    (f.people.empty() ? without : with) += 1;
  }
  EXPECT_GE(with, 5);
  EXPECT_GE(without, 4);
}

TEST(SsdPersonLocator, FindsEveryPersonAtLeast15PercentOfTheFrameTall) {
  SsdPersonLocator ssd = ssdFor(frames().front());
  expectTallPeopleFound(ssd, 0.15);
}

TEST(SsdPersonLocator, FindsNobodyWhereNobodyIs) {
  for (const AnnotatedFrame& f : frames()) {
    if (!f.people.empty()) continue;
    SsdPersonLocator ssd = ssdFor(f);
    const std::vector<PersonPoint> points = ssd.locate(frameView(f));
    EXPECT_TRUE(points.empty()) << points.size() << " people in " << f.name;
  }
}

TEST(SsdPersonLocator, PointsHaveTheSyntheticRangeAndTheBoxBearing) {
  int checked = 0;
  for (const AnnotatedFrame& f : frames()) {
    SsdPersonLocator ssd = ssdFor(f);
    const FrameView v = frameView(f);
    const std::vector<PersonBox> boxes = ssd.detect(bgrImage(v));
    const std::vector<PersonPoint> points = ssd.locate(v);
    // The depth image is valid everywhere, so every box gives a point, in the same order.
    ASSERT_EQ(points.size(), boxes.size()) << f.name;
    std::vector<cv::Rect2d> truth;
    for (const AnnotatedPerson& p : f.people) truth.push_back(p.box);
    const BoxMatching m = matchBoxes(truth, boxes);
    for (std::size_t t = 0; t < truth.size(); ++t) {
      const int d = m.truth_to_found[t];
      if (d < 0) continue;
      const PersonPoint& p = points[d];
      const CameraGeometry& g = ssd.camera();
      const double u = boxes[d].box.x + boxes[d].box.width / 2 - 0.5;
      EXPECT_NEAR(p.x - g.mount_x, f.people[t].depth, 1e-6) << f.name << " person " << t;
      EXPECT_NEAR(std::atan2(p.y - g.mount_y, p.x - g.mount_x), g.bearing(u), 1e-9);
      EXPECT_NEAR(p.confidence, boxes[d].score, 1e-9);
      ++checked;
    }
  }
  EXPECT_GE(checked, 10);
}

TEST(SsdPersonLocator, MissingModelThrowsNamingTheFile) {
  SsdConfig c = defaultSsdConfig(MODEL_DIR);
  c.graph_path = "/nonexistent/frozen.pb";
  try {
    SsdPersonLocator ssd(c, CameraGeometry::fromFov(60, 640, 0, 0));
    FAIL() << "no ModelError";
  } catch (const ModelError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/frozen.pb"), std::string::npos);
  }
}

TEST(SsdPersonLocator, CorruptModelThrowsNamingTheFile) {
  const std::string path = ::testing::TempDir() + "/corrupt_ssd.pb";
  std::ofstream(path) << "this is not a TensorFlow graph";
  SsdConfig c = defaultSsdConfig(MODEL_DIR);
  c.graph_path = path;
  try {
    SsdPersonLocator ssd(c, CameraGeometry::fromFov(60, 640, 0, 0));
    FAIL() << "no ModelError";
  } catch (const ModelError& e) {
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
  }
  std::remove(path.c_str());
}

TEST(HogPersonLocator, RunsOnEveryFrameAndGivesTheSyntheticRange) {
  // The baseline has no accuracy floor here (models/MODEL_CARD.md measures it); it must run
  // on frames of any size and its points must come from the same box-to-point step.
  int matched = 0;
  for (const AnnotatedFrame& f : frames()) {
    HogPersonLocator hog(HogConfig{}, cameraFor(f));
    const FrameView v = frameView(f);
    const std::vector<PersonBox> boxes = hog.detect(bgrImage(v));
    const std::vector<PersonPoint> points = hog.locate(v);
    ASSERT_EQ(points.size(), boxes.size()) << f.name;
    std::vector<cv::Rect2d> truth;
    for (const AnnotatedPerson& p : f.people) truth.push_back(p.box);
    const BoxMatching m = matchBoxes(truth, boxes);
    for (std::size_t t = 0; t < truth.size(); ++t)
      if (m.truth_to_found[t] >= 0) {
        EXPECT_NEAR(points[m.truth_to_found[t]].x - 0.10, f.people[t].depth, 1e-6) << f.name;
        ++matched;
      }
  }
  EXPECT_GE(matched, 1) << "HOG found no annotated person at all";
}

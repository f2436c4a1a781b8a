// ColumnLocator end to end on frames rendered by the simulator's camera model: people at
// known places must come back as points there, an empty room as none.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>

#include "ekf_dqn_safety/column_locator.h"
#include "ekf_dqn_safety/dataset.h"
#include "ekf_dqn_safety/dataset_io.h"

using namespace ekf_dqn_safety;
using ekf_dqn_sim::PersonSpec;
using ekf_dqn_sim::Vec2;

namespace {

struct Person {
  Vec2 at;
  double radius;
};

ekf_dqn_sim::WorldConfig room(const std::vector<Person>& people) {
  ekf_dqn_sim::WorldConfig w;
  w.name = "test_room";
  auto wall = [&](double x, double y, double sx, double sy) {
    ekf_dqn_sim::BoxSpec b;
    b.center = {x, y};
    b.size_x = sx, b.size_y = sy, b.size_z = 2.0;
    b.color = {170, 165, 150};
    w.boxes.push_back(b);
  };
  // 4.2 m ahead: inside the depth range, so the background has readings too.
  wall(4.2, 0, 0.1, 8), wall(-3, 0, 0.1, 8), wall(0.6, 4, 7.3, 0.1), wall(0.6, -4, 7.3, 0.1);
  const ekf_dqn_sim::Rgb colours[] = {{60, 90, 170}, {190, 60, 50}};
  for (size_t i = 0; i < people.size(); ++i) {
    PersonSpec p;
    p.name = "person_" + std::to_string(i);
    p.radius = people[i].radius;
    p.height = 1.7;
    p.color = colours[i % 2];
    p.path = {people[i].at};
    w.people.push_back(p);
  }
  return w;
}

struct RenderedRoom {
  ekf_dqn_sim::CameraConfig cam = loadCameraConfig(REPO_DIR "/config/sensors.yaml");
  ekf_dqn_sim::RgbdFrame frame;
  explicit RenderedRoom(const std::vector<Person>& people) {
    ekf_dqn_sim::RayCaster(room(people), cam).render({0, 0, 0}, frame);
    ekf_dqn_sim::Rng noise(7);
    ekf_dqn_sim::applyDepthNoise(frame, cam, noise);
  }
  CameraGeometry geometry() const {
    return CameraGeometry::fromFov(cam.hfov_deg, cam.width, cam.mount_x, cam.mount_y);
  }
  // The point of the person's surface nearest the camera: what the locator reports with
  // range_offset 0.
  Vec2 surface(const Person& p) const {
    const double dx = p.at.x - cam.mount_x, dy = p.at.y - cam.mount_y, d = std::hypot(dx, dy);
    return {p.at.x - p.radius * dx / d, p.at.y - p.radius * dy / d};
  }
};

double distance(const PersonPoint& a, const Vec2& b) { return std::hypot(a.x - b.x, a.y - b.y); }

// p per strip and the points, for the failure messages.
std::string describe(ColumnLocator& l, const ekf_dqn_sim::RgbdFrame& f,
                     const std::vector<PersonPoint>& pts) {
  std::string out = "p per strip:";
  char buf[64];
  for (float p : l.probabilities(makeBlob(frameView(f), l.info().model))) {
    std::snprintf(buf, sizeof buf, " %.2f", p);
    out += buf;
  }
  out += "; points:";
  for (const auto& q : pts) {
    std::snprintf(buf, sizeof buf, " (%.2f, %.2f, p %.2f)", q.x, q.y, q.confidence);
    out += buf;
  }
  return out;
}

ColumnLocator locator(const RenderedRoom& s, ColumnLocatorOptions o = {}) {
  return ColumnLocator(MODEL_DIR "/person_columns.yaml", s.geometry(), o);
}

}  // namespace

TEST(ColumnLocatorRender, OnePersonIsOnePointAtTheirPlace) {
  const Person p{{2.0, 0.4}, 0.22};
  const RenderedRoom s({p});
  auto l = locator(s);
  const auto pts = l.locate(frameView(s.frame));
  ASSERT_EQ(pts.size(), 1u) << describe(l, s.frame, pts);
  EXPECT_LT(distance(pts[0], s.surface(p)), 0.15) << pts[0].x << ", " << pts[0].y;
  EXPECT_GE(pts[0].confidence, l.threshold());
  // With the body radius as range offset the point is the person's centre.
  ColumnLocatorOptions centre;
  centre.range_offset = p.radius;
  const auto c = locator(s, centre).locate(frameView(s.frame));
  ASSERT_EQ(c.size(), 1u);
  EXPECT_LT(distance(c[0], p.at), 0.15) << c[0].x << ", " << c[0].y;
}

TEST(ColumnLocatorRender, TwoPeopleSideBySideAtDifferentDepthsAreTwoPoints) {
  const Person near{{1.5, 0.2}, 0.2}, far{{3.0, -0.35}, 0.2};
  const RenderedRoom s({near, far});
  auto l = locator(s);
  const auto pts = l.locate(frameView(s.frame));
  ASSERT_EQ(pts.size(), 2u) << describe(l, s.frame, pts);
  // Left to right in the image: the near person (left, positive y) first.
  EXPECT_LT(distance(pts[0], s.surface(near)), 0.2) << pts[0].x << ", " << pts[0].y;
  EXPECT_LT(distance(pts[1], s.surface(far)), 0.2) << pts[1].x << ", " << pts[1].y;
}

TEST(ColumnLocatorRender, AnEmptyRoomHasNobody) {
  const RenderedRoom s({});
  auto l = locator(s);
  const auto pts = l.locate(frameView(s.frame));
  EXPECT_TRUE(pts.empty()) << describe(l, s.frame, pts);
}

TEST(ColumnLocatorRender, AFrameOfTheWrongSizeIsAModelError) {
  RenderedRoom s({});
  FrameView v = frameView(s.frame);
  v.width = 40;
  EXPECT_THROW(locator(s).locate(v), ModelError);
}

#include "ekf_dqn_safety/annotated_frames.h"

#include <algorithm>
#include <stdexcept>

#include <yaml-cpp/yaml.h>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>

namespace ekf_dqn_safety {

namespace {

cv::Mat readImage(const YAML::Node& f, const std::string& yaml_path) {
  if (f["image"]) {
    const std::string path = f["image"].as<std::string>();
    cv::Mat img = cv::imread(path, cv::IMREAD_COLOR);
    if (img.empty())
      throw std::runtime_error(yaml_path + ": image " + path +
                               " cannot be read (scripts/install_deps.sh installs it)");
    return img;
  }
  const std::string path = f["video"].as<std::string>();
  const int index = f["frame"].as<int>();
  cv::VideoCapture cap(path);
  if (!cap.isOpened())
    throw std::runtime_error(yaml_path + ": video " + path +
                             " cannot be opened (scripts/install_deps.sh installs it)");
  // Decoding from the start, not seeking: seeking lands on key frames in some codecs.
  cv::Mat img;
  for (int i = 0; i <= index; ++i)
    if (!cap.read(img))
      throw std::runtime_error(yaml_path + ": video " + path + " has no frame " +
                               std::to_string(index));
  return img;
}

cv::Rect2d rectFromCorners(const YAML::Node& b) {
  return cv::Rect2d(cv::Point2d(b[0].as<double>(), b[1].as<double>()),
                    cv::Point2d(b[2].as<double>(), b[3].as<double>()));
}

}  // namespace

std::vector<AnnotatedFrame> loadAnnotatedFrames(const std::string& yaml_path) {
  YAML::Node root;
  try {
    root = YAML::LoadFile(yaml_path);
  } catch (const YAML::Exception& e) {
    throw std::runtime_error("annotations " + yaml_path + ": " + e.what());
  }
  std::vector<AnnotatedFrame> frames;
  const double background = root["background_depth"].as<double>();
  for (const YAML::Node& f : root["frames"]) {
    AnnotatedFrame a;
    a.name = f["name"].as<std::string>();
    a.background_depth = background;
    cv::Mat bgr = readImage(f, yaml_path);
    if (f["crop"]) {
      const YAML::Node c = f["crop"];
      bgr = bgr(cv::Rect(c[0].as<int>(), c[1].as<int>(), c[2].as<int>(), c[3].as<int>())).clone();
    }
    cv::cvtColor(bgr, a.rgb, cv::COLOR_BGR2RGB);
    for (const YAML::Node& p : f["people"])
      a.people.push_back({rectFromCorners(p["box"]), p["depth"].as<double>()});
    // Far people first, so where boxes overlap the nearer person's depth wins, as it would
    // in a real depth image.
    std::vector<AnnotatedPerson> by_range = a.people;
    std::stable_sort(
        by_range.begin(), by_range.end(),
        [](const AnnotatedPerson& x, const AnnotatedPerson& y) { return x.depth > y.depth; });
    a.depth = cv::Mat(a.rgb.rows, a.rgb.cols, CV_32F, cv::Scalar(background));
    const cv::Rect2d whole(0, 0, a.rgb.cols, a.rgb.rows);
    for (const AnnotatedPerson& p : by_range)
      a.depth(cv::Rect(p.box & whole)).setTo(cv::Scalar(p.depth));
    frames.push_back(std::move(a));
  }
  return frames;
}

FrameView frameView(const AnnotatedFrame& f) {
  FrameView v;
  v.width = f.rgb.cols;
  v.height = f.rgb.rows;
  v.rgb_encoding = "rgb8";
  v.depth_encoding = "32FC1";
  v.rgb = f.rgb.ptr<std::uint8_t>();
  v.rgb_step = f.rgb.step;
  v.depth = f.depth.ptr<float>();
  v.depth_step = f.depth.step;
  return v;
}

}  // namespace ekf_dqn_safety

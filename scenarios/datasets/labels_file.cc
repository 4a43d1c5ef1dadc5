#include "scenarios/datasets/labels_file.h"

#include <fmt/format.h>

#include <cstdint>
#include <fstream>
#include <limits>
#include <nlohmann/json.hpp>
#include <stdexcept>

namespace followsim {

namespace {

using nlohmann::json;

json boxJson(const std::optional<cv::Rect2d>& b) {
  return b ? json{b->x, b->y, b->width, b->height} : json(nullptr);
}
json vec3(const Eigen::Vector3d& v) { return {v.x(), v.y(), v.z()}; }

std::optional<cv::Rect2d> boxFrom(const json& j) {
  if (j.is_null()) return std::nullopt;
  const auto v = j.get<std::vector<double>>();
  if (v.size() != 4) throw std::runtime_error("a box needs 4 numbers");
  return cv::Rect2d(v[0], v[1], v[2], v[3]);
}
Eigen::Vector3d vec3From(const json& j) {
  const auto v = j.get<std::vector<double>>();
  if (v.size() != 3) throw std::runtime_error("a position needs 3 numbers");
  return {v[0], v[1], v[2]};
}

// An integer field, `fallback` when it is absent: a JSON integer that fits T. nlohmann's get<int>()
// of a float converts it unchecked, which is undefined behaviour out of range (found by
// fuzz_sequence: "visible_pixels_left": 3.4e129).
template <typename T>
T integerField(const json& j, const char* key, T fallback) {
  if (!j.contains(key)) return fallback;
  const json& v = j.at(key);
  const bool fits = v.is_number_unsigned()
                        ? v.get<std::uint64_t>() <= static_cast<std::uint64_t>(std::numeric_limits<T>::max())
                        : v.is_number_integer() && v.get<std::int64_t>() >= std::numeric_limits<T>::min() &&
                              v.get<std::int64_t>() <= std::numeric_limits<T>::max();
  if (!fits) throw std::runtime_error(fmt::format("'{}' is {}, not an integer that fits", key, v.dump()));
  return v.is_number_unsigned() ? static_cast<T>(v.get<std::uint64_t>()) : static_cast<T>(v.get<std::int64_t>());
}

}  // namespace

std::string labelsText(const FrameLabels& l) {
  const Odometry& o = l.odometry;
  json j{{"frame", l.frame},
         {"tick", l.tick},
         {"time_s", l.time_s},
         {"robot_world", {{"x_m", l.robot_world.x()}, {"y_m", l.robot_world.y()}, {"yaw_rad", l.robot_world.z()}}},
         {"odometry",
          {{"x_m", o.x_m}, {"y_m", o.y_m}, {"yaw_rad", o.yaw_rad}, {"v_mps", o.v_mps}, {"omega_radps", o.omega_radps}}},
         {"mask_ids", "mask value = mask_id = index in people + 1; 0 = background"}};
  j["people"] = json::array();
  for (const PersonLabel& p : l.people)
    j["people"].push_back({{"id", p.id},
                           {"mask_id", p.mask_id},
                           {"target", p.target},
                           {"visible_fraction", p.visible_fraction},
                           {"occluded", p.occluded},
                           {"truncated", p.truncated},
                           {"visible_pixels_left", p.visible_pixels_left},
                           {"box_left", boxJson(p.box_left)},
                           {"box_right", boxJson(p.box_right)},
                           {"amodal_box_left", boxJson(p.amodal_box_left)},
                           {"amodal_box_right", boxJson(p.amodal_box_right)},
                           {"pelvis_camera_m", vec3(p.pelvis_camera_m)},
                           {"heading_camera_rad", p.heading_camera_rad},
                           {"pelvis_world_m", vec3(p.pelvis_world_m)},
                           {"heading_world_rad", p.heading_world_rad}});
  return j.dump(1) + "\n";
}

FrameLabels readLabels(const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in) throw std::runtime_error("cannot read " + file.string());
  FrameLabels l;
  try {
    const json j = json::parse(in);
    l.frame = integerField(j, "frame", 0);
    l.tick = integerField(j, "tick", std::int64_t{0});
    l.time_s = j.at("time_s").get<double>();
    const json& world = j.at("robot_world");
    l.robot_world = {world.at("x_m").get<double>(), world.at("y_m").get<double>(), world.at("yaw_rad").get<double>()};
    // Older datasets have no odometry: the true pose stands in (the tracker uses the pose only).
    const json& pose = j.contains("odometry") ? j.at("odometry") : world;
    l.odometry.x_m = pose.at("x_m").get<double>();
    l.odometry.y_m = pose.at("y_m").get<double>();
    l.odometry.yaw_rad = pose.at("yaw_rad").get<double>();
    l.odometry.v_mps = pose.value("v_mps", 0.0);
    l.odometry.omega_radps = pose.value("omega_radps", 0.0);
    l.odometry.stamp_s = l.time_s;
    for (const json& p : j.value("people", json::array())) {
      PersonLabel q;
      q.id = p.at("id").get<std::string>();
      if (!p.contains("mask_id")) throw std::runtime_error("a person needs a mask_id");
      q.mask_id = integerField(p, "mask_id", 0);
      q.target = p.at("target").get<bool>();
      q.visible_fraction = p.at("visible_fraction").get<double>();
      q.occluded = p.value("occluded", false);
      q.truncated = p.value("truncated", false);
      q.visible_pixels_left = integerField(p, "visible_pixels_left", 0);
      q.box_left = boxFrom(p.value("box_left", json()));
      q.box_right = boxFrom(p.value("box_right", json()));
      q.amodal_box_left = boxFrom(p.value("amodal_box_left", json()));
      q.amodal_box_right = boxFrom(p.value("amodal_box_right", json()));
      q.pelvis_camera_m = vec3From(p.at("pelvis_camera_m"));
      q.heading_camera_rad = p.value("heading_camera_rad", 0.0);
      q.pelvis_world_m = vec3From(p.at("pelvis_world_m"));
      q.heading_world_rad = p.value("heading_world_rad", 0.0);
      l.people.push_back(std::move(q));
    }
  } catch (const std::exception& e) {
    throw std::runtime_error(fmt::format("{}: not a labels file ({})", file.string(), e.what()));
  }
  return l;
}

}  // namespace followsim

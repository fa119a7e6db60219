#pragma once
// Synthetic head digitisation for registration benchmarks ([Matthaeus2008] §3.3.3 and §6.1.1.2): scalp
// points sampled with a tracked pointer over a "hat" over the upper head plus the face, named
// landmarks, all seen from a head marker placed with a random rigid misplacement.
//
// Head-anatomy frame from the fiducials: origin midway between LPA and RPA, x towards RPA, y
// towards the nasion (orthogonalised), z = x cross y (up). "Hat": surface with z > hat_height;
// "face": y > face_front, face_low < z <= hat_height, |x| < face_half_width (all mm). Points are
// drawn uniformly by area from those parts of the surface, face_fraction of them on the face.
// Truth: ^H T_I = [R t] with R a rotation by an angle uniform in [0, max_rotation] (degrees) about
// a uniform random axis and t uniform in direction with length uniform in [0, max_translation] (mm).
// Digitised points: H p = ^H T_I (s + e), s on the surface, e ~ N(0, noise^2 I) (mm per axis).
// Landmarks: image = the named fiducial, head = ^H T_I (fiducial + N(0, landmark_noise^2 I)).
// Gross outliers (outlier_fraction of the points): moved along the surface normal by a distance
// uniform in [outlier_min, outlier_max] mm (the pointer lifted off the skin).
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "core/triangle_mesh.h"
#include "registration/landmark_file.h"

namespace cm::registration {

// Named points in image coordinates (mm).
using Fiducials = std::map<std::string, Eigen::Vector3d>;

// Reads meshes/fsaverage_fiducials.json: "nasion", "lpa", "rpa" and the object "landmarks_10_20"
// (Cz, C3, C4, ...). Throws InputError naming the file when it cannot be read or lacks nasion/lpa/rpa.
Fiducials read_fiducials(const std::string& json_path);

struct DigitizationOptions {
  int n = 500;
  double noise = 0.5;           // mm per axis
  double landmark_noise = 3.0;  // mm per axis
  double max_translation = 20;  // mm
  double max_rotation = 20;     // degrees
  double face_fraction = 0.25;
  double hat_height = 20, face_front = 40, face_low = -50, face_half_width = 45;  // mm, anatomy frame
  double outlier_fraction = 0;
  double outlier_min = 10, outlier_max = 30;  // mm
  std::vector<std::string> landmarks = {"nasion", "lpa", "rpa"};
  std::vector<std::string> targets = {"C3", "C4", "Cz"};  // those present among the fiducials
  unsigned long long seed = 1;
};

struct Digitization {
  PointMatrix points;
  std::vector<char> outlier;
  NamedPointPairs landmarks;
  NamedPointPairs targets;
  Eigen::Matrix4d T_head_from_image = Eigen::Matrix4d::Identity();
};
CM_DESCRIBE(Digitization, "a simulated digitisation", (points, "(n, 3) head-marker coordinates, mm"),
            (outlier, numbers(&Digitization::outlier), "(n,) bool: True for a planted gross outlier"),
            (landmarks, "NamedPointPairs: image = fiducial, head = noisy digitised landmark"),
            (targets, "NamedPointPairs: true positions in both frames"), (T_head_from_image))

// Throws InputError when a named landmark is missing, n < 1, or the hat/face regions hold no surface.
// The truth file of `simulate digitization` (Python Digitization.to_dict()): T_image_from_head,
// T_head_from_image, outlier_indices (0-based), targets {name: {"image": [..], "head": [..]}}; mm.
void to_json(nlohmann::json& j, const Digitization& d);

Digitization simulate_digitization(const TriangleMesh& surface, const Fiducials& fiducials,
                                   const DigitizationOptions& options);

}  // namespace cm::registration

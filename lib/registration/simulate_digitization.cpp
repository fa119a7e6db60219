#include "registration/simulate_digitization.h"

#include "core/json_eigen.h"

#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <random>

#include "core/input_error.h"
#include "core/json_file.h"
#include "core/limits.h"
#include "core/validate.h"

namespace cm::registration {
namespace {

Eigen::Vector3d vec3(const nlohmann::json& j, const std::string& path, const std::string& name) {
  if (!j.is_array() || j.size() != 3) throw_input_error(path, 0, "\"" + name + "\": expected [x, y, z] (mm)");
  return Eigen::Vector3d(j[0].get<double>(), j[1].get<double>(), j[2].get<double>());
}

struct Region {
  std::vector<Eigen::Index> faces;
  std::discrete_distribution<size_t> pick;
};

Eigen::Vector3d vertex(const TriangleMesh& m, Eigen::Index f, int k) {
  return m.vertices.row(m.faces(f, k)).transpose();
}

// Uniform point on a random triangle of the region (area-weighted), and that triangle's unit normal.
Eigen::Vector3d sample(const TriangleMesh& m, Region& r, std::mt19937_64& rng, Eigen::Vector3d& normal) {
  std::uniform_real_distribution<double> u(0, 1);
  const Eigen::Index f = r.faces[r.pick(rng)];
  double a = u(rng), b = u(rng);
  if (a + b > 1) a = 1 - a, b = 1 - b;
  const Eigen::Vector3d p0 = vertex(m, f, 0), p1 = vertex(m, f, 1), p2 = vertex(m, f, 2);
  normal = (p1 - p0).cross(p2 - p0).normalized();
  return p0 + a * (p1 - p0) + b * (p2 - p0);
}

Eigen::Vector3d unit_vector(std::mt19937_64& rng) {
  std::normal_distribution<double> g(0, 1);
  Eigen::Vector3d v(g(rng), g(rng), g(rng));
  return v.normalized();
}

}  // namespace

Fiducials read_fiducials(const std::string& path) {
  const nlohmann::json j = read_json_file(path);
  if (!j.is_object()) throw_input_error(path, 0, "expected a JSON object with nasion, lpa, rpa");
  Fiducials f;
  for (const char* k : {"nasion", "lpa", "rpa"}) {
    if (!j.contains(k)) throw_input_error(path, 0, std::string("missing fiducial \"") + k + "\"");
    f[k] = vec3(j[k], path, k);
  }
  if (j.contains("landmarks_10_20"))
    for (auto& [name, value] : j["landmarks_10_20"].items()) f[name] = vec3(value, path, name);
  return f;
}

Digitization simulate_digitization(const TriangleMesh& surface, const Fiducials& fid, const DigitizationOptions& o) {
  if (o.n < 1) throw InputError("simulate digitization: --n must be at least 1");
  require_count(o.n, limits::kMaxSimulatedSamples, "simulate digitization: --n", 1);
  require_range(o.noise, 0, limits::kMaxCoordinateMm, "simulate digitization: --noise");
  require_range(o.landmark_noise, 0, limits::kMaxCoordinateMm, "simulate digitization: --landmark-noise");
  require_range(o.max_translation, 0, limits::kMaxCoordinateMm, "simulate digitization: --misplacement mm");
  require_range(o.max_rotation, 0, 360, "simulate digitization: --misplacement degrees");
  for (const char* k : {"nasion", "lpa", "rpa"})
    if (!fid.count(k)) throw InputError(std::string("simulate digitization: fiducial \"") + k + "\" is missing");
  // Anatomy frame (rows of A are its axes in image coordinates).
  const Eigen::Vector3d origin = 0.5 * (fid.at("lpa") + fid.at("rpa"));
  const Eigen::Vector3d ex = (fid.at("rpa") - fid.at("lpa")).normalized();
  Eigen::Vector3d ey = fid.at("nasion") - origin;
  ey = (ey - ey.dot(ex) * ex).normalized();
  const Eigen::Vector3d ez = ex.cross(ey);

  Region hat, face;
  std::vector<double> hat_w, face_w;
  for (Eigen::Index f = 0; f < surface.faces.rows(); ++f) {
    const Eigen::Vector3d c = (vertex(surface, f, 0) + vertex(surface, f, 1) + vertex(surface, f, 2)) / 3 - origin;
    const double x = c.dot(ex), y = c.dot(ey), z = c.dot(ez);
    const double area =
        0.5 *
        (vertex(surface, f, 1) - vertex(surface, f, 0)).cross(vertex(surface, f, 2) - vertex(surface, f, 0)).norm();
    if (z > o.hat_height) {
      hat.faces.push_back(f);
      hat_w.push_back(area);
    } else if (y > o.face_front && z > o.face_low && std::abs(x) < o.face_half_width) {
      face.faces.push_back(f);
      face_w.push_back(area);
    }
  }
  const int n_face = int(std::lround(o.face_fraction * o.n));
  if (hat.faces.empty() || (n_face > 0 && face.faces.empty()))
    throw InputError(
        "simulate digitization: the surface has no triangles in the hat or face region "
        "(are the fiducials in the surface's frame?)");
  hat.pick = std::discrete_distribution<size_t>(hat_w.begin(), hat_w.end());
  if (!face.faces.empty()) face.pick = std::discrete_distribution<size_t>(face_w.begin(), face_w.end());

  std::mt19937_64 rng(o.seed);
  std::uniform_real_distribution<double> u(0, 1);
  std::normal_distribution<double> g(0, 1);
  Digitization d;
  const Eigen::Matrix3d R =
      Eigen::AngleAxisd(u(rng) * o.max_rotation * M_PI / 180, unit_vector(rng)).toRotationMatrix();
  const Eigen::Vector3d t = u(rng) * o.max_translation * unit_vector(rng);
  d.T_head_from_image.topLeftCorner<3, 3>() = R;
  d.T_head_from_image.topRightCorner<3, 1>() = t;
  auto to_head = [&](const Eigen::Vector3d& p) -> Eigen::Vector3d { return R * p + t; };

  const int n_outliers = int(std::lround(o.outlier_fraction * o.n));
  d.points.resize(o.n, 3);
  d.outlier.assign(size_t(o.n), 0);
  for (int i = 0; i < o.n; ++i) {
    Eigen::Vector3d normal;
    Eigen::Vector3d s = i < n_face ? sample(surface, face, rng, normal) : sample(surface, hat, rng, normal);
    s += o.noise * Eigen::Vector3d(g(rng), g(rng), g(rng));
    d.points.row(i) = to_head(s).transpose();
  }
  // Outliers spread over the point list (every k-th point), lifted along the normal.
  for (int k = 0; k < n_outliers; ++k) {
    const int i = int((long(k) * o.n) / n_outliers);
    Eigen::Vector3d normal;
    Eigen::Vector3d s = i < n_face ? sample(surface, face, rng, normal) : sample(surface, hat, rng, normal);
    s += (o.outlier_min + u(rng) * (o.outlier_max - o.outlier_min)) * normal;
    d.points.row(i) = to_head(s).transpose();
    d.outlier[size_t(i)] = 1;
  }

  auto pairs = [&](const std::vector<std::string>& names, double sigma, bool required) {
    NamedPointPairs p;
    std::vector<Eigen::Vector3d> img, head;
    for (const auto& name : names) {
      auto it = fid.find(name);
      if (it == fid.end()) {
        if (required) throw InputError("simulate digitization: no fiducial named \"" + name + "\"");
        continue;
      }
      p.names.push_back(name);
      img.push_back(it->second);
      head.push_back(to_head(it->second + sigma * Eigen::Vector3d(g(rng), g(rng), g(rng))));
    }
    p.image.resize(Eigen::Index(img.size()), 3);
    p.head.resize(Eigen::Index(img.size()), 3);
    for (size_t k = 0; k < img.size(); ++k) {
      p.image.row(Eigen::Index(k)) = img[k].transpose();
      p.head.row(Eigen::Index(k)) = head[k].transpose();
    }
    return p;
  };
  d.landmarks = pairs(o.landmarks, o.landmark_noise, true);
  d.targets = pairs(o.targets, 0.0, false);
  return d;
}

void to_json(nlohmann::json& j, const Digitization& d) {
  const Eigen::Matrix4d T = d.T_head_from_image.inverse();
  j = {{"T_image_from_head", T},
       {"T_head_from_image", d.T_head_from_image},
       {"outlier_indices", nlohmann::json::array()}};
  for (size_t i = 0; i < d.outlier.size(); ++i)
    if (d.outlier[i]) j["outlier_indices"].push_back(i);
  for (size_t i = 0; i < d.targets.names.size(); ++i) {
    const auto k = Eigen::Index(i);
    j["targets"][d.targets.names[i]] = {{"image", Eigen::Vector3d(d.targets.image.row(k).transpose())},
                                        {"head", Eigen::Vector3d(d.targets.head.row(k).transpose())}};
  }
}

}  // namespace cm::registration

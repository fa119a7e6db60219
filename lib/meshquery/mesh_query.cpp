#include "meshquery/mesh_query.h"

#include <embree3/rtcore.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include "core/input_error.h"
#include "meshquery/triangle_closest_point.h"

namespace cm::meshquery {

struct MeshQuery::Scene {
  RTCDevice device = nullptr;
  RTCScene scene = nullptr;
  ~Scene() {
    if (scene) rtcReleaseScene(scene);
    if (device) rtcReleaseDevice(device);
  }
};

namespace {

Eigen::Vector3d vertex(const TriangleMesh& m, int i) { return m.vertices.row(i).transpose(); }

// Distance along the unit ray to the plane of `face`, in double (Embree's t is float).
RayHit refine_hit(const TriangleMesh& m, int face, const Eigen::Vector3d& o, const Eigen::Vector3d& d) {
  const Eigen::Vector3d a = vertex(m, m.faces(face, 0)), b = vertex(m, m.faces(face, 1)),
                        c = vertex(m, m.faces(face, 2));
  const Eigen::Vector3d n = (b - a).cross(c - a).normalized();
  RayHit h;
  h.hit = true;
  h.face = face;
  h.face_normal = n;
  h.distance_mm = n.dot(a - o) / n.dot(d);
  h.point = o + h.distance_mm * d;
  return h;
}

struct NearestQuery {
  const TriangleMesh* mesh;
  Eigen::Vector3d p;
  double best = std::numeric_limits<double>::infinity();
  int face = -1;
  Eigen::Vector3d point;
  Eigen::Vector3d barycentric{0, 0, 0};
};

constexpr double kRadiusSlack = 1e-4;  // mm above the best distance: float bounds never cull the optimum

bool nearest_callback(RTCPointQueryFunctionArguments* args) {
  auto* q = static_cast<NearestQuery*>(args->userPtr);
  const TriangleMesh& m = *q->mesh;
  const int f = static_cast<int>(args->primID);
  const auto t =
      closest_point_on_triangle(q->p, vertex(m, m.faces(f, 0)), vertex(m, m.faces(f, 1)), vertex(m, m.faces(f, 2)));
  const double dist = (t.point - q->p).norm();
  if (dist < q->best || (dist == q->best && f < q->face)) {
    q->best = dist;
    q->face = f;
    q->point = t.point;
    q->barycentric = t.barycentric;
    const float r = static_cast<float>(dist + kRadiusSlack);
    if (r < args->query->radius) {
      args->query->radius = r;
      return true;
    }
  }
  return false;
}

struct CollectQuery {
  const TriangleMesh* mesh;
  Eigen::Vector3d p;
  double radius;
  std::vector<int> faces;
};

bool collect_callback(RTCPointQueryFunctionArguments* args) {
  auto* q = static_cast<CollectQuery*>(args->userPtr);
  const TriangleMesh& m = *q->mesh;
  const int f = static_cast<int>(args->primID);
  const auto t =
      closest_point_on_triangle(q->p, vertex(m, m.faces(f, 0)), vertex(m, m.faces(f, 1)), vertex(m, m.faces(f, 2)));
  if ((t.point - q->p).norm() <= q->radius) q->faces.push_back(f);
  return false;
}

void set_ray(RTCRayHit& rh, const Eigen::Vector3d& o, const Eigen::Vector3d& d, double t_min, double t_max) {
  rh.ray.org_x = static_cast<float>(o.x());
  rh.ray.org_y = static_cast<float>(o.y());
  rh.ray.org_z = static_cast<float>(o.z());
  rh.ray.dir_x = static_cast<float>(d.x());
  rh.ray.dir_y = static_cast<float>(d.y());
  rh.ray.dir_z = static_cast<float>(d.z());
  rh.ray.tnear = static_cast<float>(t_min);
  rh.ray.tfar = t_max > 3e38 ? std::numeric_limits<float>::infinity() : static_cast<float>(t_max);
  rh.ray.time = 0;
  rh.ray.mask = 0xFFFFFFFF;
  rh.ray.id = 0;
  rh.ray.flags = 0;
  rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
  rh.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
}

// Embree's float triangle test can let a ray through an edge or vertex it passes exactly (the
// closest points of a convex mesh lie there often). Each ray is cast three times, from its origin
// and from two origins shifted 1e-3 mm across it (120 deg apart), and the nearest hit is kept,
// measured in double along the unshifted ray.
std::array<Eigen::Vector3d, 3> offsets(const Eigen::Vector3d& d) {
  constexpr double eps = 1e-3;  // mm; float spacing at 200 mm is 1.5e-5 mm
  const Eigen::Vector3d u = d.unitOrthogonal(), v = d.cross(u);
  return {Eigen::Vector3d::Zero(), eps * u, eps * (-0.5 * u + 0.8660254037844386 * v)};
}

}  // namespace

MeshQuery::MeshQuery(TriangleMesh mesh, const std::string& source) : mesh_(std::move(mesh)), scene_(new Scene) {
  validate_mesh(mesh_, source);
  scene_->device = rtcNewDevice("threads=1");
  if (!scene_->device) throw InputError(source + ": Embree could not create a device");
  scene_->scene = rtcNewScene(scene_->device);
  // Robust mode makes the triangle test watertight: rays through an edge or vertex (closest points
  // on a convex mesh often lie there) must not slip through.
  rtcSetSceneFlags(scene_->scene, RTC_SCENE_FLAG_ROBUST);
  rtcSetSceneBuildQuality(scene_->scene, RTC_BUILD_QUALITY_HIGH);
  RTCGeometry g = rtcNewGeometry(scene_->device, RTC_GEOMETRY_TYPE_TRIANGLE);
  auto* v = static_cast<float*>(rtcSetNewGeometryBuffer(g, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3,
                                                        3 * sizeof(float), mesh_.vertices.rows()));
  for (long i = 0; i < mesh_.vertices.rows(); ++i)
    for (int k = 0; k < 3; ++k) v[3 * i + k] = static_cast<float>(mesh_.vertices(i, k));
  auto* idx = static_cast<unsigned*>(
      rtcSetNewGeometryBuffer(g, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3, 3 * sizeof(unsigned), mesh_.faces.rows()));
  for (long i = 0; i < mesh_.faces.rows(); ++i)
    for (int k = 0; k < 3; ++k) idx[3 * i + k] = static_cast<unsigned>(mesh_.faces(i, k));
  rtcCommitGeometry(g);
  rtcAttachGeometry(scene_->scene, g);
  rtcReleaseGeometry(g);
  rtcCommitScene(scene_->scene);
  if (rtcGetDeviceError(scene_->device) != RTC_ERROR_NONE)
    throw InputError(source + ": Embree could not build the scene");
}

MeshQuery::~MeshQuery() = default;

Eigen::Vector3d MeshQuery::face_normal(int f) const {
  const Eigen::Vector3d a = vertex(mesh_, mesh_.faces(f, 0)), b = vertex(mesh_, mesh_.faces(f, 1)),
                        c = vertex(mesh_, mesh_.faces(f, 2));
  return (b - a).cross(c - a).normalized();
}

RayHit MeshQuery::ray_cast(const Eigen::Vector3d& origin, const Eigen::Vector3d& direction, double t_min,
                           double t_max) const {
  const Eigen::Vector3d d = direction.normalized();
  const auto off = offsets(d);
  RayHit best;
  for (const auto& o : off) {
    RTCIntersectContext ctx;
    rtcInitIntersectContext(&ctx);
    RTCRayHit rh;
    set_ray(rh, origin + o, d, t_min, t_max);
    rtcIntersect1(scene_->scene, &ctx, &rh);
    if (rh.hit.geomID == RTC_INVALID_GEOMETRY_ID) continue;
    const RayHit h = refine_hit(mesh_, static_cast<int>(rh.hit.primID), origin, d);
    if (!best.hit || h.distance_mm < best.distance_mm) best = h;
  }
  return best;
}

RayHits MeshQuery::ray_cast(const PointMatrix& origins, const PointMatrix& directions) const {
  if (origins.rows() != directions.rows()) throw InputError("ray_cast: origins and directions differ in number");
  const long n = origins.rows();
  RayHits batch{std::vector<RayHit>(size_t(n))};
  std::vector<RayHit>& out = batch.hits;
  RTCIntersectContext ctx;
  rtcInitIntersectContext(&ctx);
  for (long b = 0; b < n; b += 16)
    for (int pass = 0; pass < 3; ++pass) {
      alignas(64) RTCRayHit16 rh;
      alignas(64) int valid[16];
      for (int k = 0; k < 16; ++k) {
        const long i = b + k;
        valid[k] = i < n ? -1 : 0;
        const Eigen::Vector3d d =
            i < n ? Eigen::Vector3d(directions.row(i).transpose().normalized()) : Eigen::Vector3d::UnitZ();
        const Eigen::Vector3d o =
            i < n ? Eigen::Vector3d(origins.row(i).transpose() + offsets(d)[pass]) : Eigen::Vector3d::Zero();
        rh.ray.org_x[k] = static_cast<float>(o.x());
        rh.ray.org_y[k] = static_cast<float>(o.y());
        rh.ray.org_z[k] = static_cast<float>(o.z());
        rh.ray.dir_x[k] = static_cast<float>(d.x());
        rh.ray.dir_y[k] = static_cast<float>(d.y());
        rh.ray.dir_z[k] = static_cast<float>(d.z());
        rh.ray.tnear[k] = 0;
        rh.ray.tfar[k] = std::numeric_limits<float>::infinity();
        rh.ray.time[k] = 0;
        rh.ray.mask[k] = 0xFFFFFFFF;
        rh.ray.id[k] = static_cast<unsigned>(k);
        rh.ray.flags[k] = 0;
        rh.hit.geomID[k] = RTC_INVALID_GEOMETRY_ID;
        rh.hit.instID[0][k] = RTC_INVALID_GEOMETRY_ID;
      }
      rtcIntersect16(valid, scene_->scene, &ctx, &rh);
      for (int k = 0; k < 16 && b + k < n; ++k) {
        if (rh.hit.geomID[k] == RTC_INVALID_GEOMETRY_ID) continue;
        const RayHit h = refine_hit(mesh_, static_cast<int>(rh.hit.primID[k]), origins.row(b + k).transpose(),
                                    directions.row(b + k).transpose().normalized());
        if (!out[b + k].hit || h.distance_mm < out[b + k].distance_mm) out[b + k] = h;
      }
    }
  return batch;
}

ClosestPoint MeshQuery::closest_point(const Eigen::Vector3d& p) const {
  NearestQuery q{&mesh_, p, std::numeric_limits<double>::infinity(), -1, p, {0, 0, 0}};
  RTCPointQuery query;
  query.x = static_cast<float>(p.x());
  query.y = static_cast<float>(p.y());
  query.z = static_cast<float>(p.z());
  query.time = 0;
  query.radius = std::numeric_limits<float>::infinity();
  RTCPointQueryContext ctx;
  rtcInitPointQueryContext(&ctx);
  rtcPointQuery(scene_->scene, &query, &ctx, nearest_callback, &q);
  return {q.point, q.best, q.face, q.barycentric.minCoeff() > 1e-6};
}

ClosestPoints MeshQuery::closest_points(const PointMatrix& points) const {
  ClosestPoints out;
  for (Eigen::Index i = 0; i < points.rows(); ++i) out.points.push_back(closest_point(points.row(i).transpose()));
  return out;
}

std::vector<int> MeshQuery::faces_within(const Eigen::Vector3d& p, double radius_mm) const {
  CollectQuery q{&mesh_, p, radius_mm, {}};
  RTCPointQuery query;
  query.x = static_cast<float>(p.x());
  query.y = static_cast<float>(p.y());
  query.z = static_cast<float>(p.z());
  query.time = 0;
  query.radius = static_cast<float>(radius_mm + kRadiusSlack);
  RTCPointQueryContext ctx;
  rtcInitPointQueryContext(&ctx);
  rtcPointQuery(scene_->scene, &query, &ctx, collect_callback, &q);
  std::sort(q.faces.begin(), q.faces.end());
  return q.faces;
}

bool MeshQuery::inside(const Eigen::Vector3d& p) const {
  // Odd number of crossings = inside; three irrational directions, majority vote, so a ray through
  // an edge or vertex (counted twice or not at all) cannot decide alone.
  static const Eigen::Vector3d dirs[3] = {Eigen::Vector3d(0.5773502691896258, 0.5345224838248488, 0.6172133998483676),
                                          Eigen::Vector3d(-0.7071067811865476, 0.3090169943749474, -0.6360098247050688),
                                          Eigen::Vector3d(0.2588190451025208, -0.8660254037844386, 0.4275930409713658)};
  int votes = 0;
  for (const auto& dir : dirs) {
    const Eigen::Vector3d d = dir.normalized();
    int crossings = 0;
    double t = 0;
    for (int guard = 0; guard < 100000; ++guard) {
      RTCIntersectContext ctx;
      rtcInitIntersectContext(&ctx);
      RTCRayHit rh;
      set_ray(rh, p, d, t, 1e30);
      rtcIntersect1(scene_->scene, &ctx, &rh);
      if (rh.hit.geomID == RTC_INVALID_GEOMETRY_ID) break;
      ++crossings;
      t = std::nextafter(rh.ray.tfar, std::numeric_limits<float>::infinity()) + 1e-5f;
    }
    votes += crossings % 2;
  }
  return votes >= 2;
}

double MeshQuery::signed_distance(const Eigen::Vector3d& p) const {
  const ClosestPoint c = closest_point(p);
  // Closest point inside a face: p - c lies along that face's normal, whose side is the answer.
  // On an edge or vertex the adjacent faces may disagree, so parity decides.
  if (c.in_face_interior && c.distance_mm > 1e-9)
    return face_normal(c.face).dot(p - c.point) > 0 ? c.distance_mm : -c.distance_mm;
  return inside(p) ? -c.distance_mm : c.distance_mm;
}

Eigen::VectorXd MeshQuery::signed_distances(const PointMatrix& points) const {
  Eigen::VectorXd d(points.rows());
  for (Eigen::Index i = 0; i < points.rows(); ++i) d(i) = signed_distance(points.row(i).transpose());
  return d;
}

}  // namespace cm::meshquery

#include "navigator/image_frames.h"

namespace cm::navigator {

Eigen::Matrix4d localite_image_from_world(const io::NiftiGrid& t1) {
  const io::NiftiGrid g = t1.to_ras();
  Eigen::Matrix4d vox_to_L = Eigen::Matrix4d::Identity();
  for (int a = 0; a < 3; ++a) vox_to_L(a, a) = g.pixdim[a];
  vox_to_L(0, 3) = -g.pixdim[0] * (double(g.dims[0]) / 2.0 - 1);
  vox_to_L(1, 3) = -g.pixdim[1] * (double(g.dims[1]) / 2.0);
  vox_to_L(2, 3) = -g.pixdim[2] * (double(g.dims[2]) / 2.0 - 1);
  return vox_to_L * g.world().inverse();
}

Eigen::Matrix4d brainsight_from_world(const io::NiftiGrid& t1) {
  const io::NiftiGrid g = t1.to_ras();
  Eigen::Matrix4d vox_to_B = Eigen::Matrix4d::Identity();
  vox_to_B(0, 0) = -g.pixdim[0];
  vox_to_B(0, 3) = g.pixdim[0] * double(g.dims[0] - 1);
  vox_to_B(1, 1) = -g.pixdim[1];
  vox_to_B(1, 3) = g.pixdim[1] * double(g.dims[1] - 1);
  vox_to_B(2, 2) = g.pixdim[2];
  return vox_to_B * g.world().inverse();
}

}  // namespace cm::navigator

// Every embedded kernel program builds on the available OpenCL device (PoCL on the CI machine, a
// GPU where there is one), and its build log reports no error. Skipped without a device.
#include <gtest/gtest.h>

#include <algorithm>

#include "opencl/internal/kernel_args.h"
#include "opencl/opencl_runtime.h"

namespace {

TEST(OpenCLPrograms, EmbeddedProgramsAreTheKernelFiles) {
  const auto files = cm::opencl::program_files();
  for (const char* f : {"coil_field.cl", "field_matrix.cl", "field_matrix_exact.cl", "grid_field.cl", "stats_map.cl"})
    EXPECT_NE(std::find(files.begin(), files.end(), f), files.end()) << f;
  for (const auto& f : files) EXPECT_EQ(f.substr(f.size() - 3), ".cl");
}

TEST(OpenCLPrograms, EveryProgramBuilds) {
  if (!cm::opencl::available()) GTEST_SKIP() << "no OpenCL device";
  for (const auto& file : cm::opencl::program_files()) {
    SCOPED_TRACE(file);
    EXPECT_NO_THROW(cm::opencl::build_program(file));
  }
}

TEST(OpenCLPrograms, MissingKernelAndArgumentCountAreReported) {
  if (!cm::opencl::available()) GTEST_SKIP() << "no OpenCL device";
  EXPECT_THROW(cm::opencl::kernel("grid_field.cl", "no_such_kernel"), std::runtime_error);
  // grid_field takes 8 arguments (the first a buffer); a struct with that buffer alone must not pass.
  struct TooFew {
    cl::Buffer values;
    auto fields() const { return std::tie(values); }
  };
  cl::Kernel k = cm::opencl::kernel("grid_field.cl", "grid_field");
  EXPECT_THROW(cm::opencl::set_args(k, TooFew{cm::opencl::upload(std::vector<float>{0.0f})}, "grid_field"),
               std::logic_error);
}

TEST(OpenCLPrograms, WorkGroupSizeFitsTheKernel) {
  if (!cm::opencl::available()) GTEST_SKIP() << "no OpenCL device";
  auto& rt = cm::opencl::runtime();
  for (const auto& [file, name] :
       std::vector<std::pair<std::string, std::string>>{{"coil_field.cl", "coil_field_A"},
                                                        {"stats_map.cl", "stats_kendall_merge"},
                                                        {"field_matrix.cl", "field_matrix_grid"}}) {
    cl::Kernel k = cm::opencl::kernel(file, name);
    const size_t local = cm::opencl::local_size(k);
    EXPECT_GE(local, 1u) << name;
    EXPECT_LE(local, k.getWorkGroupInfo<CL_KERNEL_WORK_GROUP_SIZE>(rt.device)) << name;
  }
}

TEST(OpenCLPrograms, UploadReadRoundTrip) {
  if (!cm::opencl::available()) GTEST_SKIP() << "no OpenCL device";
  cm::PointMatrix p(3, 3);
  p << 1, 2, 3, -4.5, 5.25, 6, 7, 8, -9.125;
  const cm::PointMatrix back = cm::opencl::read_points(cm::opencl::upload_points(p), 3);
  EXPECT_EQ((back - p).cwiseAbs().maxCoeff(), 0.0);  // exactly representable in float
}

}  // namespace

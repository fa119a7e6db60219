// NIfTI-1 header parser (io/nifti_header.h): against the headers VTK's NIfTI writer produces
// (plain and gzip), byte-swapped headers, and each corrupt field, including the header that
// crashed vtkNIFTIImageReader (fuzzing, docs/reliability.md).
#include <gtest/gtest.h>

#include <algorithm>
#include <cstring>
#include <vector>

#include "core/input_error.h"
#include "io/nifti_file.h"
#include "io/nifti_header.h"
#include "io_fixtures.h"

namespace cm {
namespace {

// A valid 348-byte header of a 6 x 5 x 4 int16 image, 1.5 x 2 x 2.5 mm voxels, in host order.
std::string header() {
  std::string h(352, '\0');
  auto put = [&](size_t at, auto v) { std::memcpy(&h[at], &v, sizeof v); };
  put(0, int32_t(348));
  const int16_t dim[8] = {3, 6, 5, 4, 1, 1, 1, 1};
  for (int i = 0; i < 8; ++i) put(40 + 2 * i, dim[i]);
  put(70, int16_t(4));
  put(72, int16_t(16));
  const float pixdim[4] = {1, 1.5f, 2, 2.5f};
  for (int i = 0; i < 4; ++i) put(76 + 4 * i, pixdim[i]);
  put(108, 352.0f);
  put(254, int16_t(1));
  put(280, 1.5f);
  std::memcpy(&h[344], "n+1\0", 4);
  return h;
}

std::string swapped(std::string h) {
  auto swap = [&](size_t at, size_t n) { std::reverse(h.begin() + long(at), h.begin() + long(at + n)); };
  swap(0, 4);
  for (size_t i = 0; i < 8; ++i) swap(40 + 2 * i, 2);
  swap(70, 2), swap(72, 2);
  for (size_t i = 0; i < 8; ++i) swap(76 + 4 * i, 4);
  swap(108, 4), swap(252, 2), swap(254, 2);
  for (size_t i = 0; i < 12; ++i) swap(280 + 4 * i, 4);
  return h;
}

void expect_error(const std::string& bytes, const std::string& part) {
  try {
    io::parse_nifti_header(bytes, "x.nii");
    FAIL() << "expected InputError containing " << part;
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(part), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("x.nii"), std::string::npos) << e.what();
  }
}

TEST(NiftiHeader, ReadsWhatVtkWrites) {
  const std::string dir = test::temp_dir();
  for (const std::string name : {"g.nii", "g.nii.gz"}) {
    io::write_nifti(dir + "/" + name, std::vector<double>(4 * 3 * 2, 1.0), {1, 2, 3}, {0.5, 0.75, 2}, {4, 3, 2});
    const io::NiftiHeader h = io::read_nifti_header(dir + "/" + name);
    EXPECT_EQ(h.dim[0], 3) << name;
    EXPECT_EQ(h.dim[1], 4);
    EXPECT_EQ(h.dim[2], 3);
    EXPECT_EQ(h.dim[3], 2);
    EXPECT_EQ(h.datatype, 64);  // float64
    EXPECT_EQ(h.bitpix, 64);
    EXPECT_EQ(h.pixdim[1], 0.5);
    EXPECT_EQ(h.pixdim[2], 0.75);
    EXPECT_EQ(h.pixdim[3], 2.0);
    EXPECT_GE(h.vox_offset, 352);
    EXPECT_EQ(h.spatial_voxels(), 24);
    EXPECT_EQ(h.data_bytes(), h.vox_offset + 24 * 8);
  }
}

TEST(NiftiHeader, EitherByteOrder) {
  for (bool swap : {false, true}) {
    const io::NiftiHeader h = io::parse_nifti_header(swap ? swapped(header()) : header(), "x.nii");
    EXPECT_EQ(h.byte_swapped, swap);
    EXPECT_EQ(h.dim[1], 6);
    EXPECT_EQ(h.dim[3], 4);
    EXPECT_EQ(h.datatype, 4);
    EXPECT_EQ(h.pixdim[3], 2.5);
    EXPECT_EQ(h.sform_code, 1);
  }
}

TEST(NiftiHeader, CorruptFieldsAreInputErrors) {
  auto with = [](size_t at, auto v) {
    std::string h = header();
    std::memcpy(&h[at], &v, sizeof v);
    return h;
  };
  expect_error(header().substr(0, 200), "truncated");
  expect_error(with(0, int32_t(540)), "NIfTI-2");
  expect_error(with(0, int32_t(12)), "sizeof_hdr");
  expect_error(with(344, int32_t(0)), "magic");
  expect_error(with(344, *reinterpret_cast<const int32_t*>("ni1")), "pair");
  expect_error(with(40, int16_t(0)), "dim[0]");
  expect_error(with(40, int16_t(8)), "dim[0]");
  expect_error(with(44, int16_t(-5)), "dim[2]");
  expect_error(with(70, int16_t(128)), "datatype 128");  // RGB
  expect_error(with(72, int16_t(0)), "bitpix 0");
  expect_error(with(80, std::nanf("")), "pixdim[1]");
  expect_error(with(84, 0.0f), "pixdim[2]");
  expect_error(with(108, 0.0f), "vox_offset");
  expect_error(with(284, std::numeric_limits<float>::infinity()), "sform");
  // The header that crashed vtkNIFTIImageReader: datatype 25600 (100 byte-swapped), bitpix 0.
  std::string crash = with(70, int16_t(25600));
  std::memcpy(&crash[72], "\0\0", 2);
  expect_error(crash, "datatype 25600");
}

}  // namespace
}  // namespace cm

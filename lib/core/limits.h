#pragma once
// Size and range limits for input, checked before anything is allocated, so a hostile or corrupt
// file (a header declaring 2e9 elements, a zlib bomb, a generator asked for 1e9 turns) gets a clear
// InputError stating the limit instead of std::bad_alloc or hours of work. Each is sized so real
// data stays far below it; docs/reliability.md lists them with the real-world sizes they guard.
#include <cstddef>

namespace cm::limits {

// Coordinates (mm): anything beyond 1 km is a unit or corruption error (a head is ~200 mm; robot
// workspaces ~2 m). Also keeps squared distances far from overflow.
constexpr double kMaxCoordinateMm = 1e6;

// Coil elements (segments + rings + dipoles) in one coil. SimNIBS .ccd/.tcd coils hold 1e3-1e5
// elements, the thesis coils < 1e4; 2e6 elements take ~110 MB.
constexpr size_t kMaxCoilElements = 2000000;
// |weight| of a segment or ring (ampere-turns per ampere) and |moment| of a dipole (A m^2 per
// ampere): real coils have weights ~1 and moments < 1; larger values overflow field sums.
constexpr double kMaxCoilWeight = 1e6;
// Bytes one base64+zlib float64 array of a .tcd may inflate to: an (N, 3) array of
// kMaxCoilElements points. Decompression stops there (zlib bombs).
constexpr size_t kMaxTcdArrayBytes = kMaxCoilElements * 3 * sizeof(double);

// |dI/dt| (A/s) and |current| (A) of a field request: stimulators reach ~3e8 A/s and ~1e4 A.
constexpr double kMaxDidt = 1e12;
constexpr double kMaxCurrent = 1e9;

// Samples of a simulated calibration session (the QR36 paper uses 500).
constexpr size_t kMaxCalibrationSamples = 1000000;

// Pulses of a simulated mapping session and points of a simulated digitisation (real sessions:
// 1e2-1e4 pulses, 1e2-1e3 points).
constexpr size_t kMaxSimulatedSamples = 10000000;

// Points a trajectory planner samples on the coil casing / head (default a few thousand).
constexpr size_t kMaxCasingPoints = 250000;

// Triangle-mesh vertices and faces (face indices are 32-bit): cortex meshes hold 1e5-1e6
// vertices, high-resolution head meshes ~5e6.
constexpr size_t kMaxMeshVertices = 100000000;
constexpr size_t kMaxMeshFaces = 200000000;

// Voxels of a NIfTI image read for a head model (override: headmodel --max-voxels). A 0.5 mm
// whole-head 7 T scan has ~1.5e8 voxels; 2^28 int16 voxels take 512 MB.
constexpr size_t kMaxVoxels = size_t(1) << 28;

}  // namespace cm::limits

#pragma once
// Otsu's threshold (N. Otsu, IEEE Trans. SMC 9(1):62-66, 1979) for the air/tissue split of an MRI
// ([Matthaeus2008] §3.3.2: "a threshold filter to obtain a binary image"): over a histogram of `bins` equal
// bins spanning [min, max] of the finite values, the bin edge t maximising the between-class
// variance w0(t) w1(t) (mu0(t) - mu1(t))^2. Values in the image's units; returns the threshold
// (voxels > threshold are tissue). Throws InputError when bins is outside [2, 2^20], there are no
// finite values or all are equal.
#include <vector>

namespace cm::headmodel {

double otsu_threshold(const std::vector<double>& values, int bins = 256);

}  // namespace cm::headmodel

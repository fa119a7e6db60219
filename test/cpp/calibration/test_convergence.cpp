// A cheaper version of the paper's convergence study (Results, Tables 1 and 3) on the simulated
// protocol: QR36 trained on poses 1..n for n = 5..30, tested on poses 251..500.
// The full run (n = 5..250) is `corticomap calibrate --convergence` and docs/calibration.md.
#include <gtest/gtest.h>

#include "calibration/convergence.h"
#include "calibration_fixtures.h"
#include "core/input_error.h"

namespace cm::calibration {
namespace {

class Convergence : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    data_ = new CalibrationData(test::noisy(500, 2018).data);
    qr36_ = new std::vector<ConvergenceRow>(convergence_run(*data_, "qr36", 5, 30, {251, 500}));
    qr24_ = new std::vector<ConvergenceRow>(convergence_run(*data_, "qr24", 5, 30, {251, 500}));
  }
  static void TearDownTestSuite() {
    delete data_;
    delete qr36_;
    delete qr24_;
  }
  static CalibrationData* data_;
  static std::vector<ConvergenceRow>*qr36_, *qr24_;
};
CalibrationData* Convergence::data_ = nullptr;
std::vector<ConvergenceRow>* Convergence::qr36_ = nullptr;
std::vector<ConvergenceRow>* Convergence::qr24_ = nullptr;

TEST_F(Convergence, Qr36MinimumIsThePapersWithin15Percent) {
  const auto stats = convergence_statistics(*qr36_, "e_t");
  ASSERT_EQ(stats.size(), 5u);
  EXPECT_EQ(stats[0].label, "min");
  EXPECT_NEAR(stats[0].row.errors.e_t, 0.2143, 0.15 * 0.2143);
  EXPECT_LE(stats[0].row.errors.e_t, stats[2].row.errors.e_t);
  EXPECT_LE(stats[2].row.errors.e_t, stats[4].row.errors.e_t);
}

TEST_F(Convergence, Qr36Below03mmWithin15Poses) {
  const auto t = convergence_threshold(*qr36_, "e_t", 0.3);
  EXPECT_GE(t.first_n, 5);
  EXPECT_LE(t.first_n, 15);
  EXPECT_GE(convergence_threshold(*qr36_, "e_t", 0.4).first_n, 5);
  EXPECT_LE(convergence_threshold(*qr36_, "e_t", 0.4).first_n, t.first_n);
}

TEST_F(Convergence, Qr24IsWorseBecauseOfEz) {
  for (size_t k = 0; k < qr36_->size(); ++k) {
    const auto& a = (*qr36_)[k].errors;
    const auto& b = (*qr24_)[k].errors;
    EXPECT_EQ(a.e_z, 0);
    EXPECT_GT(b.e_z, 0);
    EXPECT_NEAR(b.e_t, b.e_M + b.e_P + b.e_z, 1e-12);
  }
  // At every n from 20 on, QR24's total exceeds QR36's, and without e_z the two are close.
  for (size_t k = 15; k < qr36_->size(); ++k) {
    const auto& a = (*qr36_)[k].errors;
    const auto& b = (*qr24_)[k].errors;
    EXPECT_GT(b.e_t, a.e_t) << "n = " << (*qr36_)[k].n;
    EXPECT_NEAR(b.e_t - b.e_z, a.e_t, 0.1 * a.e_t) << "n = " << (*qr36_)[k].n;
  }
  EXPECT_GT(convergence_statistics(*qr24_, "e_t")[0].row.errors.e_t,
            convergence_statistics(*qr36_, "e_t")[0].row.errors.e_t);
}

TEST_F(Convergence, ThresholdAndPercentileBookkeeping) {
  std::vector<ConvergenceRow> rows(5);
  const double e[] = {0.5, 0.35, 0.25, 0.31, 0.28};
  for (size_t i = 0; i < 5; ++i) {
    rows[i].n = i + 5;
    rows[i].errors.e_t = e[i];
  }
  const auto t = convergence_threshold(rows, "e_t", 0.3);
  EXPECT_EQ(t.first_n, 7);
  EXPECT_EQ(t.stays_n, 9);
  EXPECT_EQ(convergence_threshold(rows, "e_t", 0.2).first_n, -1);
  const auto s = convergence_statistics(rows, "e_t");
  EXPECT_EQ(s[0].row.n, 7u);  // 0.25
  EXPECT_EQ(s[1].row.n, 9u);  // sorted index 1: 0.28
  EXPECT_EQ(s[2].row.n, 8u);  // median 0.31
  EXPECT_EQ(s[4].row.n, 5u);  // 0.5
  EXPECT_THROW(convergence_run(*data_, "qr36", 5, 260, {251, 500}), InputError);
}

}  // namespace
}  // namespace cm::calibration

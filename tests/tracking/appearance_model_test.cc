#include "tracking/appearance_model.h"

#include <gtest/gtest.h>

#include "synthetic_stereo.h"

namespace followsim {
namespace {

using testing::makeFrame;
using testing::personBox;
using testing::SyntheticPerson;
using testing::testCalibration;

PartHistograms describePerson(AppearanceModel& m, const SyntheticPerson& p) {
  const auto c = testCalibration();
  const StereoFrame f = makeFrame(c, {p}, 0);
  m.setFrame(f.left, cv::Rect(0, 0, f.left.cols, f.left.rows));
  return m.describe(personBox(c, p));
}

TEST(AppearanceModel, NccSeparatesRedFromBlueShirt) {
  AppearanceModel m;
  SyntheticPerson red, blue;
  blue.shirt = cv::Scalar(200, 60, 30);
  const PartHistograms a = describePerson(m, red);
  const PartHistograms b = describePerson(m, blue);
  ASSERT_TRUE(a.valid && b.valid);
  const double different = AppearanceModel::ncc(a.upper, b.upper);
  EXPECT_LT(different, 0.2);
  m.init(a);
  EXPECT_GT(m.similarity(a) - m.similarity(b), 0.4);
}

TEST(AppearanceModel, SameClothesScoreNearOne) {
  AppearanceModel m;
  SyntheticPerson near_person, far_person;
  far_person.z_m = 5, far_person.x_m = 0.8;  // other size, other place
  m.init(describePerson(m, near_person));
  EXPECT_GT(m.similarity(describePerson(m, far_person)), 0.9);
}

TEST(AppearanceModel, NoUpdateWhenDepthRatioBelowGamma) {
  AppearanceModel m;  // gamma 0.6
  SyntheticPerson red, blue;
  blue.shirt = cv::Scalar(200, 60, 30);
  const PartHistograms a = describePerson(m, red), b = describePerson(m, blue);
  m.init(a);
  const cv::Mat before = m.model().upper.clone();
  EXPECT_FALSE(m.update(b, 0.59));
  EXPECT_EQ(cv::norm(m.model().upper, before, cv::NORM_L1), 0.0);
  EXPECT_TRUE(m.update(b, 0.6));
  EXPECT_GT(cv::norm(m.model().upper, before, cv::NORM_L1), 0.0);
}

TEST(AppearanceModel, SearchFindsShiftedPerson) {
  const auto c = testCalibration();
  AppearanceModel m;
  SyntheticPerson p;
  m.init(describePerson(m, p));
  SyntheticPerson moved = p;
  moved.x_m = 0.3;  // about 42 px to the right at 3 m
  const StereoFrame f = makeFrame(c, {moved}, 0);
  m.setFrame(f.left, cv::Rect(0, 0, f.left.cols, f.left.rows));
  const auto hits = m.search(personBox(c, p), 80, 2);
  ASSERT_FALSE(hits.empty());
  const cv::Rect2d truth = personBox(c, moved);
  EXPECT_NEAR(hits[0].box.x + 0.5 * hits[0].box.width, truth.x + 0.5 * truth.width, 4.0);
}

}  // namespace
}  // namespace followsim

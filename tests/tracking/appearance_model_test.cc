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
  ASSERT_TRUE(a.valid() && b.valid());
  const double different = AppearanceModel::ncc(a.upper, b.upper);
  EXPECT_LT(different, 0.2);
  m.init(a);
  EXPECT_GT(m.similarity(a) - m.similarity(b), 0.4);
}

// A region with no pixels (a band outside the frame's region) matches nothing: OpenCV's
// correlation of a constant histogram, such as one of zeros, is 1.
TEST(AppearanceModel, NccOfAnEmptyHistogramIsNoMatch) {
  AppearanceModel m;
  const PartHistograms a = describePerson(m, SyntheticPerson{});
  const cv::Mat nothing = cv::Mat::zeros(a.lower.size(), CV_32F);
  EXPECT_GT(AppearanceModel::ncc(a.lower, a.lower), 0.99);
  EXPECT_EQ(AppearanceModel::ncc(a.lower, nothing), -1);
  EXPECT_EQ(AppearanceModel::ncc(nothing, a.lower), -1);
  EXPECT_EQ(AppearanceModel::ncc(a.lower, m.colours(cv::Rect2d(-50, -50, 10, 10))), -1);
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

// Close up the legs leave the image: the shirt alone is compared, and nothing is learnt from
// half a person.
TEST(AppearanceModel, APersonCutOffByTheImageIsComparedByThePartInView) {
  const auto c = testCalibration();
  AppearanceModel m;
  SyntheticPerson red, blue;
  blue.shirt = cv::Scalar(200, 60, 30);
  m.init(describePerson(m, red));
  // The same box seen through a region that ends at the bottom of the shirt.
  auto cutOff = [&](const SyntheticPerson& p) {
    const StereoFrame f = makeFrame(c, {p}, 0);
    const cv::Rect2d box = personBox(c, p);
    m.setFrame(f.left, cv::Rect(0, 0, f.left.cols, static_cast<int>(box.y + 0.52 * box.height)));
    return m.describe(box);
  };
  const PartHistograms same = cutOff(red), other = cutOff(blue);
  ASSERT_TRUE(same.upper_seen && !same.lower_seen);
  EXPECT_FALSE(same.valid());
  EXPECT_GT(m.similarity(same), 0.9);
  EXPECT_LT(m.similarity(other), 0.2);
  EXPECT_NEAR(m.similarity(other), AppearanceModel::ncc(m.model().upper, other.upper), 1e-9);
  const cv::Mat before = m.model().upper.clone();
  EXPECT_FALSE(m.update(other, 1.0));
  EXPECT_EQ(cv::norm(m.model().upper, before, cv::NORM_L1), 0.0);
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

TEST(AppearanceModel, SilhouetteExtentMeasuresTheWidthInThisFrame) {
  const auto c = testCalibration();
  const double fx = c.intrinsics.fx, z = 3.0;
  for (const double width_m : {0.3, 0.5, 0.8}) {  // a side view, a front view, a stride
    SyntheticPerson p;
    p.width_m = width_m;
    p.x_m = 0.2;
    const StereoFrame f = makeFrame(c, {p}, 0);
    AppearanceModel m;
    m.setFrame(f.left, cv::Rect(0, 0, f.left.cols, f.left.rows));
    const cv::Rect2d truth = personBox(c, p);
    double left = 0, right = 0;
    ASSERT_TRUE(m.silhouetteExtent(truth.x + 0.5 * truth.width, truth.y, truth.br().y,
                                   0.5 * fx * 0.16 / z, 0.5 * fx * 1.1 / z, &left, &right));
    EXPECT_NEAR(left, truth.x, 4) << width_m;
    EXPECT_NEAR(right, truth.br().x, 4) << width_m;
  }
}

TEST(AppearanceModel, SilhouetteExtentTakesTheGivenColoursTheBackgroundLacks) {
  // Close up, the head is out of view, and an arm held out is skin, in no strip of clothes.
  const auto c = testCalibration();
  const double fx = c.intrinsics.fx, z = 3.0;
  SyntheticPerson p;
  StereoFrame f = makeFrame(c, {p}, 0);
  const cv::Rect2d body = personBox(c, p);
  // An arm held a little away from the side: a strip of skin beside the body.
  const cv::Rect arm(static_cast<int>(body.x) - 16, static_cast<int>(body.y + 0.3 * body.height), 17,
                     static_cast<int>(0.35 * body.height));
  f.left(arm).setTo(cv::Scalar(120, 160, 225));
  AppearanceModel m;
  m.setFrame(f.left, cv::Rect(0, 0, f.left.cols, f.left.rows));
  const cv::Mat skin = m.colours(arm);
  auto left_edge = [&](const cv::Mat& also_person) {
    double left = 0, right = 0;
    // Rows below the head, as when it is above the image.
    EXPECT_TRUE(m.silhouetteExtent(body.x + 0.5 * body.width, body.y + 0.2 * body.height, body.br().y, 0.5 * fx * 0.16 / z,
                                   0.5 * fx * 1.1 / z, &left, &right, also_person));
    EXPECT_NEAR(right, body.br().x, 4);
    return left;
  };
  EXPECT_NEAR(left_edge(cv::Mat()), body.x, 4);
  EXPECT_NEAR(left_edge(skin), arm.x, 4);
}

// A thin band in the trousers' colour runs across the background (a skirting board, a shelf's
// edge, a dark strip along a wall): in every column beside the person a few rows hold the
// person's colours, and they are not the person.
TEST(AppearanceModel, SilhouetteExtentIgnoresAThinBandInThePersonsColoursBesideIt) {
  const auto c = testCalibration();
  const double fx = c.intrinsics.fx, z = 3.0;
  SyntheticPerson p;
  StereoFrame f = makeFrame(c, {p}, 0);
  const cv::Rect2d body = personBox(c, p);
  const int band_rows = static_cast<int>(0.06 * body.height);
  const cv::Rect band(0, static_cast<int>(body.y + 0.85 * body.height), f.left.cols, band_rows);
  // The band: the trousers' own pixels, repeated across the image, behind the person.
  const cv::Rect pants(static_cast<int>(body.x), static_cast<int>(body.y + 0.7 * body.height),
                       static_cast<int>(body.width), band_rows);
  const cv::Mat person_part = f.left(cv::Rect(body) & band).clone(), texture = f.left(pants).clone();
  for (int x = 0; x < f.left.cols; x += texture.cols) {
    const cv::Rect to = cv::Rect(x, band.y, texture.cols, band_rows) & band;
    texture(cv::Rect(0, 0, to.width, to.height)).copyTo(f.left(to));
  }
  person_part.copyTo(f.left(cv::Rect(body) & band));
  AppearanceModel m;
  m.setFrame(f.left, cv::Rect(0, 0, f.left.cols, f.left.rows));
  double left = 0, right = 0;
  ASSERT_TRUE(m.silhouetteExtent(body.x + 0.5 * body.width, body.y, body.br().y, 0.5 * fx * 0.16 / z,
                                 0.5 * fx * 1.1 / z, &left, &right));
  EXPECT_NEAR(left, body.x, 4);
  EXPECT_NEAR(right, body.br().x, 4);
}

TEST(AppearanceModel, GainUndoesAGlobalDropInBrightness) {
  const auto c = testCalibration();
  SyntheticPerson p;
  p.pants = cv::Scalar(70, 40, 40);  // dark trousers turn grey when dimmed
  AppearanceModel m;
  const StereoFrame bright = makeFrame(c, {p}, 0);
  m.setFrame(bright.left, cv::Rect(0, 0, bright.left.cols, bright.left.rows));
  m.init(m.describe(personBox(c, p)));
  cv::Mat dim;
  bright.left.convertTo(dim, -1, 0.3);
  const double ratio = AppearanceModel::meanBrightness(bright.left) / AppearanceModel::meanBrightness(dim);
  EXPECT_NEAR(ratio, 1 / 0.3, 0.2);
  m.setFrame(dim, cv::Rect(0, 0, dim.cols, dim.rows));
  const double uncorrected = m.similarity(m.describe(personBox(c, p)));
  m.setFrame(dim, cv::Rect(0, 0, dim.cols, dim.rows), ratio);
  const double corrected = m.similarity(m.describe(personBox(c, p)));
  EXPECT_GT(corrected, 0.9);
  EXPECT_LT(uncorrected, corrected - 0.2);
}

}  // namespace
}  // namespace followsim

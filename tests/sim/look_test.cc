// What domain randomization changes in the simulator (SceneLook, clothes textures, camera noise)
// and what it must not: geometry, depth and instance masks; and the defaults change nothing.

#include <gtest/gtest.h>

#include <cmath>
#include <opencv2/core.hpp>

#include "sim/egl_context.h"
#include "sim/instance_masks.h"
#include "sim/person_model.h"
#include "sim/stereo_renderer.h"
#include "sim/world.h"
#include "tests/sim/one_person_scene.h"

namespace followsim {
namespace {

using test::oneStandingPerson;

struct Frame {
  cv::Mat left, right, depth, depth_right, mask_left, mask_right;
};

Frame renderAt(const SceneConfig& config, double t_s) {
  processEglContext();
  World world(config);
  StereoRenderer renderer(world, config.camera);
  world.advanceTo(t_s);
  Frame f;
  renderer.renderColour(f.left, f.right, &f.depth, &f.depth_right);
  instanceMaskFromDepth(world, 0, f.depth, f.mask_left);
  instanceMaskFromDepth(world, 1, f.depth_right, f.mask_right);
  return f;
}

bool same(const cv::Mat& a, const cv::Mat& b) {
  return a.size() == b.size() && a.type() == b.type() && cv::norm(a, b, cv::NORM_INF) == 0;
}

SceneConfig smallScene() {
  SceneConfig c = oneStandingPerson(3.0);
  c.camera.width = 320;
  c.camera.height = 240;
  return c;
}

SurfaceTexture checker(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double repeat) {
  SurfaceTexture t;
  t.builtin = "checker";
  t.rgb1 = a;
  t.rgb2 = b;
  t.repeat = repeat;
  return t;
}

TEST(CameraNoise, HasTheRequestedSpreadAndIsReproducibleFromItsKey) {
  const cv::Mat grey(240, 320, CV_8UC3, cv::Scalar(128, 128, 128));
  cv::Mat a = grey.clone(), b = grey.clone(), c = grey.clone();
  addCameraNoise(a, 4.0, 17);
  addCameraNoise(b, 4.0, 17);
  addCameraNoise(c, 4.0, 18);
  EXPECT_TRUE(same(a, b));
  EXPECT_FALSE(same(a, c));
  cv::Mat diff;
  a.convertTo(diff, CV_64F);
  diff -= cv::Scalar::all(128);
  cv::Scalar mean, sd;
  cv::meanStdDev(diff.reshape(1), mean, sd);
  EXPECT_NEAR(mean[0], 0.0, 0.05);
  EXPECT_NEAR(sd[0], 4.0, 0.1);
  // Sigma 0 is a no-op.
  cv::Mat d = grey.clone();
  addCameraNoise(d, 0.0, 17);
  EXPECT_TRUE(same(d, grey));
}

TEST(CameraNoise, ChangesTheColourImagesButNotDepthOrMasks) {
  SceneConfig clean = smallScene();
  SceneConfig noisy = clean;
  noisy.camera.noise_sigma = 3.0;
  const Frame a = renderAt(clean, 0.2), b = renderAt(noisy, 0.2), b2 = renderAt(noisy, 0.2);
  EXPECT_FALSE(same(a.left, b.left));
  EXPECT_FALSE(same(a.right, b.right));
  EXPECT_TRUE(same(a.depth, b.depth));
  EXPECT_TRUE(same(a.mask_left, b.mask_left));
  EXPECT_TRUE(same(a.mask_right, b.mask_right));
  // Reproducible, and different between the two cameras, ticks and seeds.
  EXPECT_TRUE(same(b.left, b2.left));
  cv::Mat dl, dr;
  cv::subtract(b.left, a.left, dl, cv::noArray(), CV_16S);
  cv::subtract(b.right, a.right, dr, cv::noArray(), CV_16S);
  EXPECT_FALSE(same(dl, dr));
  // The noise alone (noisy minus clean at the same tick) is drawn anew each tick.
  const Frame a4 = renderAt(clean, 0.4), b4 = renderAt(noisy, 0.4);
  cv::Mat dl4;
  cv::subtract(b4.left, a4.left, dl4, cv::noArray(), CV_16S);
  EXPECT_FALSE(same(dl, dl4));
  SceneConfig reseeded = noisy;
  reseeded.seed = noisy.seed + 1;
  EXPECT_FALSE(same(b.left, renderAt(reseeded, 0.2).left));
}

TEST(SceneLook, DefaultsComposeTheSceneAsBefore) {
  const SceneConfig config = smallScene();
  const SceneLook look;
  EXPECT_EQ(look.light_intensity, 1.0);
  EXPECT_FALSE(look.has_light_direction);
  EXPECT_TRUE(look.floor.builtin.empty());
  EXPECT_TRUE(look.wall.builtin.empty());
  EXPECT_EQ(CameraConfig{}.noise_sigma, 0.0);
  EXPECT_TRUE(Clothes{}.shirt_texture.builtin.empty());
  EXPECT_TRUE(Clothes{}.pants_texture.builtin.empty());
  // No assets, no materials on people: the MJCF is what it was before randomization existed.
  const std::string xml = composeSceneXml(config);
  EXPECT_EQ(xml.find("<asset>"), std::string::npos);
  EXPECT_EQ(xml.find("material="), std::string::npos);
  EXPECT_EQ(personAssetsMjcf(config.people[0], "person0"), "");
}

TEST(SceneLook, FloorWallsAndLightsChangeOnlyHowTheSceneLooks) {
  const SceneConfig plain = smallScene();
  SceneConfig looked = plain;
  looked.look.floor = checker({0.8, 0.2, 0.2}, {0.2, 0.2, 0.8}, 0.5);
  looked.look.wall = checker({0.2, 0.7, 0.2}, {0.1, 0.4, 0.1}, 1.0);
  looked.look.light_intensity = 0.5;
  looked.look.has_light_direction = true;
  looked.look.light_direction = {0, 1, -1};
  World a(plain), b(looked);
  const mjModel* ma = a.model();
  const mjModel* mb = b.model();
  const int floor_mat = mj_name2id(mb, mjOBJ_MATERIAL, "followsim_floor");
  const int wall_mat = mj_name2id(mb, mjOBJ_MATERIAL, "followsim_wall");
  ASSERT_GE(floor_mat, 0);
  ASSERT_GE(wall_mat, 0);
  EXPECT_EQ(mb->geom_matid[mj_name2id(mb, mjOBJ_GEOM, "floor")], floor_mat);
  EXPECT_EQ(mb->geom_matid[mj_name2id(mb, mjOBJ_GEOM, "wall_north")], wall_mat);
  EXPECT_NE(mb->geom_matid[mj_name2id(mb, mjOBJ_GEOM, "pillar_n")], wall_mat);
  EXPECT_NEAR(mb->light_dir[1], std::sqrt(0.5), 1e-6);
  EXPECT_NEAR(mb->light_dir[2], -std::sqrt(0.5), 1e-6);
  for (int i = 0; i < 3 * ma->nlight; ++i) EXPECT_FLOAT_EQ(mb->light_diffuse[i], 0.5f * ma->light_diffuse[i]);
  EXPECT_FLOAT_EQ(mb->vis.headlight.diffuse[0], 0.5f * ma->vis.headlight.diffuse[0]);
  // Same geometry: the same number of geoms (people and world), placed alike.
  ASSERT_EQ(ma->ngeom, mb->ngeom);

  const Frame fa = renderAt(plain, 0.2), fb = renderAt(looked, 0.2);
  EXPECT_FALSE(same(fa.left, fb.left));
  EXPECT_TRUE(same(fa.depth, fb.depth));
  EXPECT_TRUE(same(fa.mask_left, fb.mask_left));
  EXPECT_TRUE(same(fa.mask_right, fb.mask_right));
}

TEST(SceneLook, TexturedClothesKeepThePersonsShapeAndMask) {
  const SceneConfig plain = smallScene();
  SceneConfig textured = plain;
  Clothes& c = textured.people[0].clothes;
  c.shirt_texture = checker({0.9, 0.9, 0.9}, {0.1, 0.1, 0.1}, 6);
  c.pants_texture = checker({0.2, 0.3, 0.8}, {0.1, 0.1, 0.3}, 4);
  c.pants_texture.mark = "random";
  c.pants_texture.random = 0.1;
  const std::string xml = personMjcf(textured.people[0], "person0");
  EXPECT_NE(xml.find("material=\"person0_shirt\""), std::string::npos);
  EXPECT_NE(xml.find("material=\"person0_pants\""), std::string::npos);
  EXPECT_NE(personAssetsMjcf(textured.people[0], "person0").find("builtin=\"checker\""), std::string::npos);

  const Frame fa = renderAt(plain, 0.2), fb = renderAt(textured, 0.2);
  EXPECT_FALSE(same(fa.left, fb.left));
  EXPECT_TRUE(same(fa.depth, fb.depth));
  EXPECT_TRUE(same(fa.mask_left, fb.mask_left));
  // The texture shows: the shirt's checks give the torso more contrast than a plain shirt.
  cv::Scalar mean_a, sd_a, mean_b, sd_b;
  cv::Mat person = fa.mask_left == 1;
  cv::meanStdDev(fa.left, mean_a, sd_a, person);
  cv::meanStdDev(fb.left, mean_b, sd_b, person);
  EXPECT_GT(sd_b[1], sd_a[1]);
}

}  // namespace
}  // namespace followsim

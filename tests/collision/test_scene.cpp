#include "multigoal/collision/scene.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "multigoal/core/errors.h"

namespace multigoal::collision {
namespace {

const std::string kFixtures = MULTIGOAL_TEST_FIXTURES_DIR;

std::string write(const std::string& name, const std::string& content) {
  const auto path = std::filesystem::temp_directory_path() /
                    ("multigoal_scene_" + std::to_string(::getpid()) + "_" + name);
  std::ofstream(path) << content;
  return path.string();
}

std::string errorOf(const std::string& path) {
  try {
    loadScene(path);
  } catch (const DataError& e) {
    return e.what();
  }
  return "no error";
}

TEST(SceneYaml, LoadsEveryShapeWithItsPose) {
  const Scene scene = loadScene(kFixtures + "/scene.yaml");
  ASSERT_EQ(scene.objects.size(), 4u);
  EXPECT_EQ(scene.name, "fixture");
  EXPECT_EQ(scene.objects[0].shape.type, Shape::Type::kBox);
  EXPECT_TRUE(scene.objects[0].shape.size.isApprox(Eigen::Vector3d(0.2, 0.3, 0.4)));
  // A cylinder given by its end points: length 1, centred between them, axis along y.
  const SceneObject& rod = scene.objects[1];
  EXPECT_EQ(rod.shape.type, Shape::Type::kCylinder);
  EXPECT_DOUBLE_EQ(rod.shape.length, 1.0);
  EXPECT_TRUE(rod.X_WS.translation().isApprox(Eigen::Vector3d(0.3, 0, 0.1)));
  EXPECT_LT((rod.X_WS.linear().col(2).cwiseAbs() - Eigen::Vector3d::UnitY()).norm(), 1e-12);
  // Quaternion w x y z: 90 degrees about x takes the capsule's z axis to -y.
  EXPECT_LT((scene.objects[2].X_WS.linear().col(2) - Eigen::Vector3d(0, -1, 0)).norm(), 1e-12);
  EXPECT_EQ(scene.find("ball"), 3);
  EXPECT_EQ(scene.find("nothing"), -1);
}

TEST(SceneYaml, BadInputNamesFileLineObjectAndProblem) {
  struct Case {
    const char* name;
    const char* text;
    const char* message;  // after "PATH:"
  };
  const Case cases[] = {
      {"negative", "objects:\n  - {id: a, shape: sphere, radius: -0.1}\n",
       "2: object 'a'.radius: must be positive, got -0.1"},
      {"missing", "objects:\n  - {id: b, shape: box}\n", "2: object 'b': missing key 'size'"},
      {"unknown", "objects:\n  - {id: c, shape: torus, radius: 1}\n",
       "2: object 'c'.shape: unknown shape type 'torus' (known: box, sphere, cylinder, capsule, "
       "cone)"},
      {"sizes", "objects:\n  - {id: d, shape: box, size: [1, 0, 1]}\n",
       "2: object 'd'.size: box sizes must be positive"},
      {"count", "objects:\n  - {id: e, shape: box, size: [1, 1]}\n",
       "2: object 'e'.size: expected 3 numbers, got 2"},
      {"duplicate",
       "objects:\n  - {id: f, shape: sphere, radius: 1}\n  - {id: f, shape: sphere, radius: 1}\n",
       "3: object 'f': duplicate id"},
  };
  for (const auto& c : cases) {
    const std::string path = write(std::string(c.name) + ".yaml", c.text);
    EXPECT_EQ(errorOf(path), path + ":" + c.message) << c.name;
  }
  const std::string truncated =
      write("truncated.yaml", "objects:\n  - {id: g, shape: box, size: [1");
  EXPECT_EQ(errorOf(truncated).rfind(truncated + ":", 0), 0u) << errorOf(truncated);
}

TEST(MoveItScene, ImportsObjectPosesShapesAndSubframes) {
  const Scene scene = loadScene(kFixtures + "/two_boxes.scene");
  EXPECT_EQ(scene.name, "two_boxes");
  ASSERT_EQ(scene.objects.size(), 3u);
  EXPECT_EQ(scene.objects[0].id, "table");
  EXPECT_TRUE(scene.objects[0].X_WS.translation().isApprox(Eigen::Vector3d(0.5, 0, -0.1)));
  EXPECT_EQ(scene.objects[1].id, "post");
  EXPECT_EQ(scene.objects[2].id, "post/1");
  EXPECT_EQ(scene.objects[1].shape.type, Shape::Type::kCylinder);
  EXPECT_DOUBLE_EQ(scene.objects[1].shape.radius, 0.02);
  EXPECT_DOUBLE_EQ(scene.objects[1].shape.length, 0.4);
  // Object pose (90 degrees about z, quaternion x y z w in the file) times the shape pose.
  EXPECT_LT((scene.objects[1].X_WS.translation() - Eigen::Vector3d(-0.2, 0.6, 0.2)).norm(), 1e-12);
  EXPECT_LT((scene.objects[2].X_WS.translation() - Eigen::Vector3d(-0.2, 0.6, 0.45)).norm(), 1e-12);

  const Scene old = loadScene(kFixtures + "/old_layout.scene");
  ASSERT_EQ(old.objects.size(), 1u);
  EXPECT_EQ(old.objects[0].shape.type, Shape::Type::kSphere);
  EXPECT_TRUE(old.objects[0].X_WS.translation().isApprox(Eigen::Vector3d(0.3, 0, 0.5)));
}

TEST(MoveItScene, BadInput) {
  struct Case {
    const char* name;
    const char* text;
    const char* message;
  };
  const Case cases[] = {
      {"truncated", "s\n* a\n0 0 0\n0 0 0 1\n1\nbox\n1 1\n",
       "7: object 'a': expected 3 numbers (box sizes), got 2"},
      {"end", "s\n* a\n0 0 0\n0 0 0 1\n1\nbox\n1 1 1\n",
       "7: object 'a': unexpected end of file, expected shape position"},
      {"negative", "s\n* a\n1\nsphere\n-2\n0 0 0\n0 0 0 1\n0 0 0 0\n.\n",
       "5: object 'a': sphere radius must be positive"},
      {"mesh", "s\n* a\n1\nmesh\n", "4: object 'a': mesh shapes are not supported; use primitives"},
      {"unknown", "s\n* a\n1\nteapot\n",
       "4: object 'a': unknown shape type 'teapot' (known: box, sphere, cylinder, cone)"},
      {"nan", "s\n* a\n1\nsphere\nnan\n",
       "5: object 'a': 'nan' is not a finite number (sphere radius)"},
      {"header", "s\nbox\n", "2: expected '* object id' or '.'"},
  };
  for (const auto& c : cases) {
    const std::string path = write(std::string(c.name) + ".scene", c.text);
    EXPECT_EQ(errorOf(path), path + ":" + c.message) << c.name;
  }
}

}  // namespace
}  // namespace multigoal::collision

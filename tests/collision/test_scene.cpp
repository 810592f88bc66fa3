#include "multigoal/collision/scene.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "multigoal/core/errors.h"
#include "scratch_dir.h"

namespace multigoal::collision {
namespace {

const std::string kFixtures = MULTIGOAL_TEST_FIXTURES_DIR;

std::string write(const std::string& name, const std::string& content) {
  const auto path = multigoal::tests::scratchDir() / ("scene_" + name);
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
      {"huge", "s\n* a\n1\nbox\n1e200 1 1\n", "5: object 'a': box sizes beyond 1000 m"},
      {"far", "s\n* a\n1\nsphere\n1\n0 2e3 0\n0 0 0 1\n",
       "6: object 'a': coordinates beyond 1000 m"},
  };
  for (const auto& c : cases) {
    const std::string path = write(std::string(c.name) + ".scene", c.text);
    EXPECT_EQ(errorOf(path), path + ":" + c.message) << c.name;
  }
  // A quaternion whose norm overflows a double is still a rotation: x = y = 1e308 is the half
  // turn about (1, 1, 0) / sqrt(2).
  const Scene big = loadScene(
      write("overflow.scene", "s\n* a\n1\nsphere\n1\n0 0 0\n1e308 1e308 0 0\n0 0 0 0\n.\n"));
  ASSERT_EQ(big.objects.size(), 1u);
  const Eigen::Matrix3d half_turn =
      Eigen::AngleAxisd(M_PI, Eigen::Vector3d(1, 1, 0).normalized()).toRotationMatrix();
  EXPECT_LT((big.objects[0].X_WS.linear() - half_turn).cwiseAbs().maxCoeff(), 1e-12);
}

// The same scene in MoveIt's two formats: the planning-scene YAML gives what the .scene text
// gives, object by object (a second route to every shape, dimension order and pose).
TEST(MoveItPlanningSceneYaml, GivesWhatTheSceneTextGives) {
  const Scene text = loadScene(kFixtures + "/two_boxes.scene");
  const Scene yaml = loadScene(kFixtures + "/two_boxes.yaml");
  EXPECT_EQ(yaml.name, "two_boxes");
  ASSERT_EQ(yaml.objects.size(), text.objects.size());
  ASSERT_EQ(yaml.objects.size(), 3u);
  for (std::size_t i = 0; i < yaml.objects.size(); ++i) {
    const SceneObject& a = yaml.objects[i];
    const SceneObject& b = text.objects[i];
    EXPECT_EQ(a.id, b.id);
    EXPECT_EQ(a.shape.type, b.shape.type) << a.id;
    EXPECT_EQ(a.shape.size, b.shape.size) << a.id;
    EXPECT_EQ(a.shape.radius, b.shape.radius) << a.id;
    EXPECT_EQ(a.shape.length, b.shape.length) << a.id;
    EXPECT_LT((a.X_WS.matrix() - b.X_WS.matrix()).cwiseAbs().maxCoeff(), 1e-12) << a.id;
  }
  // The cylinder's [height, radius] in SolidPrimitive's order.
  EXPECT_EQ(yaml.objects[1].id, "post");
  EXPECT_EQ(yaml.objects[1].shape.length, 0.4);
  EXPECT_EQ(yaml.objects[1].shape.radius, 0.02);
  EXPECT_EQ(yaml.objects[2].id, "post/1");
}

// What ros2 topic echo writes for a CollisionObject: the operation byte as the character
// "\0"; and an orientation left all zero (a ROS 1 Pose never set) is the identity, as MoveIt
// reads it.
TEST(MoveItPlanningSceneYaml, TakesTheEchoedByteAndAnUnsetOrientation) {
  const Scene scene = loadScene(
      write("echo.yaml",
            "world:\n  collision_objects:\n  - id: a\n    operation: \"\\0\"\n"
            "    pose: {position: {x: 1, y: 2, z: 3}, orientation: {x: 0, y: 0, z: 0, w: 0}}\n"
            "    primitives: [{type: 2, dimensions: [0.1]}]\n"
            "    primitive_poses: [{position: [0, 0, 0], orientation: [0, 0, 0, 0]}]\n"));
  ASSERT_EQ(scene.objects.size(), 1u);
  EXPECT_EQ(scene.objects[0].X_WS.translation(), Eigen::Vector3d(1, 2, 3));
  EXPECT_EQ(scene.objects[0].X_WS.linear(), Eigen::Matrix3d::Identity());
}

// Objects in a frame of fixed_frame_transforms are placed by its transform; the planning frame
// (the transforms' child, as MoveIt writes them; ROS 1's leading '/' dropped) and no frame at
// all are the scene's.
TEST(MoveItPlanningSceneYaml, PlacesObjectsGivenInAFixedFrame) {
  const std::string sphere =
      "    primitives: [{type: sphere, dimensions: [0.1]}]\n"
      "    primitive_poses: [{position: [0.1, 0, 0], orientation: [0, 0, 0, 1]}]\n";
  // As MoveIt's Transforms::copyTransforms writes them: the fixed frame in the header, the
  // planning frame as the child, the planning frame's own identity entry among them. "table" is
  // 1 m up and turned by pi/2 about z: its x axis is the world's y.
  const std::string fixed =
      "fixed_frame_transforms:\n"
      "- header: {frame_id: table}\n"
      "  child_frame_id: /world\n"
      "  transform: {translation: {x: 0, y: 0, z: 1}, "
      "rotation: {x: 0, y: 0, z: 0.7071067811865476, w: 0.7071067811865476}}\n"
      "- header: {frame_id: world}\n"
      "  child_frame_id: world\n"
      "  transform: {translation: {x: 0, y: 0, z: 0}, rotation: {x: 0, y: 0, z: 0, w: 1}}\n";
  const Scene scene = loadScene(
      write("frames.yaml", fixed +
                               "world:\n  collision_objects:\n"
                               "  - id: on_table\n    header: {frame_id: table}\n" +
                               sphere + "  - id: in_world\n    header: {frame_id: world}\n" +
                               sphere + "  - id: unframed\n" + sphere));
  ASSERT_EQ(scene.objects.size(), 3u);
  EXPECT_LT((scene.objects[0].X_WS.translation() - Eigen::Vector3d(0, 0.1, 1)).norm(), 1e-12);
  EXPECT_LT((scene.objects[0].X_WS.linear().col(0) - Eigen::Vector3d(0, 1, 0)).norm(), 1e-12);
  EXPECT_EQ(scene.objects[1].X_WS.translation(), Eigen::Vector3d(0.1, 0, 0));
  EXPECT_EQ(scene.objects[2].X_WS.translation(), Eigen::Vector3d(0.1, 0, 0));

  // A frame neither the scene's nor fixed (a robot link's, say) is refused at its line. The
  // scene's frame comes from the scene alone, never from its objects: without fixed frames it
  // is "world" (issue 32: objects that all named base_link were read as if it were the world).
  std::string error =
      errorOf(write("frames_bad.yaml", fixed +
                                           "world:\n  collision_objects:\n  - id: held\n"
                                           "    header: {frame_id: tool0}\n" +
                                           sphere));
  EXPECT_NE(error.find(":11: object 'held'.header.frame_id: 'tool0' is neither the scene's frame "
                       "'world' nor one of its fixed_frame_transforms"),
            std::string::npos)
      << error;
  error = errorOf(write("frames_two.yaml",
                        "world:\n  collision_objects:\n  - id: a\n"
                        "    header: {frame_id: base_link}\n" +
                            sphere + "  - id: b\n    header: {frame_id: base_link}\n" + sphere));
  EXPECT_NE(error.find(":4: object 'a'.header.frame_id: 'base_link' is neither the scene's frame "
                       "'world' nor one of its fixed_frame_transforms"),
            std::string::npos)
      << error;
  EXPECT_EQ(loadScene(write("frames_world.yaml",
                            "world:\n  collision_objects:\n  - id: a\n"
                            "    header: {frame_id: world}\n" +
                                sphere))
                .objects.size(),
            1u);
  // MotionBenchMaker writes the planning frame's own entry without a header: the identity.
  const Scene headless =
      loadScene(write("frames_headless.yaml",
                      "fixed_frame_transforms:\n  - transform:\n      rotation: [0, 0, 0, 1]\n"
                      "      translation: [0, 0, 0]\n    child_frame_id: world\n"
                      "world:\n  collision_objects:\n  - id: a\n    header: {frame_id: world}\n" +
                          sphere));
  EXPECT_EQ(headless.objects.size(), 1u);
  error = errorOf(write("frames_headless_moved.yaml",
                        "fixed_frame_transforms:\n  - transform:\n      rotation: [0, 0, 0, 1]\n"
                        "      translation: [1, 0, 0]\n    child_frame_id: world\nworld: {}\n"));
  EXPECT_NE(error.find("fixed_frame_transforms[0].transform: the planning frame 'world' placed "
                       "other than at itself"),
            std::string::npos)
      << error;
  error = errorOf(
      write("frames_twice.yaml",
            fixed + fixed.substr(std::string("fixed_frame_transforms:\n").size()) + "world: {}\n"));
  EXPECT_NE(error.find("fixed_frame_transforms[2].header.frame_id: given twice"), std::string::npos)
      << error;
  // Transforms to two planning frames, or the planning frame placed away from itself,
  // contradict the file.
  error = errorOf(write("frames_parents.yaml",
                        "fixed_frame_transforms:\n"
                        "- {header: {frame_id: a}, child_frame_id: world, transform: {}}\n"
                        "- {header: {frame_id: b}, child_frame_id: base, transform: {}}\n"
                        "world: {}\n"));
  EXPECT_NE(error.find(":3: fixed_frame_transforms[1].child_frame_id: 'base', but an earlier "
                       "transform's is 'world'"),
            std::string::npos)
      << error;
  error = errorOf(
      write("frames_self.yaml",
            "fixed_frame_transforms:\n- header: {frame_id: world}\n  child_frame_id: world\n"
            "  transform: {translation: {x: 1, y: 0, z: 0}, rotation: {x: 0, y: 0, z: 0, w: 1}}\n"
            "world: {}\n"));
  EXPECT_NE(error.find(":4: fixed_frame_transforms[0].transform: the planning frame 'world' "
                       "placed other than at itself"),
            std::string::npos)
      << error;
  // Components far below the smallest normal double still give a rotation, not NaN.
  const Scene tiny =
      loadScene(write("frames_tiny.yaml",
                      "world:\n  collision_objects:\n  - id: a\n"
                      "    primitives: [{type: sphere, dimensions: [0.1]}]\n"
                      "    primitive_poses: [{position: [0, 0, 0], orientation: [0, 0, "
                      "1e-320, 1e-320]}]\n"));
  ASSERT_EQ(tiny.objects.size(), 1u);
  EXPECT_TRUE(tiny.objects[0].X_WS.matrix().allFinite());
  EXPECT_LT((tiny.objects[0].X_WS.linear().col(0) - Eigen::Vector3d(0, 1, 0)).norm(), 1e-12);
}

// The matrix as MotionBenchMaker writes it (rows as lists) and as ros2 topic echo prints
// AllowedCollisionEntry (rows as maps of `enabled`), with default entries: each true pair once.
TEST(MoveItPlanningSceneYaml, ReadsTheAllowedCollisionMatrix) {
  const std::string lists = write("acm_lists.yaml",
                                  "allowed_collision_matrix:\n"
                                  "  entry_names: [a, b, c]\n"
                                  "  entry_values:\n"
                                  "    - [false, true, false]\n"
                                  "    - [true, false, True]\n"
                                  "    - [false, true, false]\n"
                                  "  default_entry_names: [d, e]\n"
                                  "  default_entry_values: [true, false]\n"
                                  "world: {collision_objects: []}\n");
  const std::string maps = write("acm_maps.yaml",
                                 "allowed_collision_matrix:\n"
                                 "  entry_names:\n  - a\n  - b\n  - c\n"
                                 "  entry_values:\n"
                                 "  - enabled:\n    - false\n    - true\n    - false\n"
                                 "  - enabled:\n    - true\n    - false\n    - true\n"
                                 "  - enabled:\n    - false\n    - true\n    - false\n"
                                 "  default_entry_names:\n  - d\n"
                                 "  default_entry_values:\n  - true\n"
                                 "world: {collision_objects: []}\n");
  for (const std::string& path : {lists, maps}) {
    const AllowedCollisionMatrix acm = loadAllowedCollisionMatrix(path);
    EXPECT_EQ(acm.names, (std::vector<std::string>{"a", "b", "c"})) << path;
    EXPECT_TRUE(acm.allows("a", "b") && acm.allows("b", "a") && acm.allows("c", "b")) << path;
    EXPECT_FALSE(acm.allows("a", "c") || acm.allows("a", "a")) << path;
    // d's default: with any name but an entry pair of false, as MoveIt looks it up.
    EXPECT_TRUE(acm.allows("d", "a") && acm.allows("zz", "d")) << path;
    EXPECT_FALSE(acm.allows("zz", "a")) << path;  // no entry and no default: checked
    EXPECT_FALSE(acm.empty()) << path;
  }
  // e's false default vetoes d's true one.
  EXPECT_FALSE(loadAllowedCollisionMatrix(lists).allows("d", "e"));
  // An entry of false is not overridden by a default of true: the entry comes first.
  AllowedCollisionMatrix m;
  m.names = {"wrist", "can"};
  m.enabled = {{0, 0}, {0, 0}};
  m.defaults = {{"wrist", true}};
  EXPECT_FALSE(m.allows("wrist", "can"));
  EXPECT_TRUE(m.allows("wrist", "bin"));
  // None, and none in a scene that is not MoveIt's.
  EXPECT_TRUE(loadAllowedCollisionMatrix(write("acm_none.yaml", "world: {}\n")).empty());
  EXPECT_TRUE(loadAllowedCollisionMatrix(kFixtures + "/scene.yaml").empty());
}

TEST(MoveItPlanningSceneYaml, BadAllowedCollisionMatrixNamesTheLineAndTheEntry) {
  struct Case {
    const char* name;
    const char* matrix;
    const char* message;
  };
  const Case cases[] = {
      {"short", "  entry_names: [a, b]\n  entry_values:\n    - [false, true]\n    - [true]\n",
       ":5: allowed_collision_matrix.entry_values[1]: expected 2 values, one per entry name"},
      {"rows", "  entry_names: [a, b]\n  entry_values:\n    - [false, true]\n",
       ":4: allowed_collision_matrix.entry_values: expected one row per name (2)"},
      {"orphans", "  entry_values: garbage\n",
       ":2: allowed_collision_matrix.entry_values: values without names"},
      {"orphan_defaults", "  default_entry_values: [true, 7]\n",
       ":2: allowed_collision_matrix.default_entry_values: values without names"},
      {"word", "  entry_names: [a, b]\n  entry_values:\n    - [false, yes]\n    - [yes, false]\n",
       ":4: allowed_collision_matrix.entry_values[0][1]: expected true or false"},
      {"mirror",
       "  entry_names: [a, b]\n  entry_values:\n    - [false, true]\n    - [false, false]\n",
       ":5: allowed_collision_matrix.entry_values[1][0]: differs from entry_values[0][1] ('b' and "
       "'a'): the matrix must be symmetric"},
      {"twice",
       "  entry_names: [a, a]\n  entry_values:\n    - [false, true]\n    - [true, false]\n",
       ":2: allowed_collision_matrix.entry_names: name 'a' twice"},
      {"defaults", "  default_entry_names: [a, b]\n  default_entry_values: [true]\n",
       ":3: allowed_collision_matrix.default_entry_values: expected one value per name (2)"},
  };
  for (const auto& c : cases) {
    const std::string path = write(
        std::string("acm_") + c.name + ".yaml",
        std::string("allowed_collision_matrix:\n") + c.matrix + "world: {collision_objects: []}\n");
    std::string error = "no error";
    try {
      loadAllowedCollisionMatrix(path);
    } catch (const DataError& e) {
      error = e.what();
    }
    EXPECT_EQ(error, path + c.message) << c.name;
  }
}

TEST(MoveItPlanningSceneYaml, BadInputNamesFileLineObjectAndProblem) {
  struct Case {
    const char* name;
    const char* text;
    const char* message;
  };
  const std::string head = "world:\n  collision_objects:\n  - id: a\n";
  const std::string box = "    primitives: [{type: 1, dimensions: [1, 1, 1]}]\n";
  const std::string at =
      "    primitive_poses: [{position: [0, 0, 0], orientation: [0, 0, 0, 1]}]\n";
  const Case cases[] = {
      {"mesh", "    meshes: [{vertices: []}]\n",
       "4: object 'a'.meshes: meshes are not supported; use primitives"},
      {"dims", "    primitives: [{type: 3, dimensions: [1]}]\n",
       "4: object 'a'.primitives[0].dimensions: a cylinder has 2 dimensions [height, radius]"},
      {"type", "    primitives: [{type: 9, dimensions: [1]}]\n",
       "4: object 'a'.primitives[0].type: unknown primitive type '9' (known: 1 box, 2 sphere, 3 "
       "cylinder, 4 cone)"},
      {"negative", "    primitives: [{type: sphere, dimensions: [-1]}]\n",
       "4: object 'a'.primitives[0].dimensions: must be positive"},
      {"huge", "    primitives: [{type: box, dimensions: [1e200, 1, 1]}]\n",
       "4: object 'a'.primitives[0].dimensions: beyond 1000 m"},
      {"control", "    operation: \"\\x01\"\n",
       "4: object 'a'.operation: only ADD (0) is supported, got '\\x01'"},
      {"far", "    pose: {position: {x: 1e9, y: 0, z: 0}}\n",
       "4: object 'a'.pose.position: coordinates beyond 1000 m"},
      {"count", "    primitive_poses: []\n",
       "4: object 'a'.primitive_poses: expected one pose per primitive (1)"},
      {"remove", "    operation: 1\n",
       "4: object 'a'.operation: only ADD (0) is supported, got '1'"},
      {"axis", "    pose: {position: {x: 1, y: 2}}\n",
       "4: object 'a'.pose.position: missing key 'z'"},
  };
  for (const auto& c : cases) {
    // The case's own line first, so that it is line 4; then what an object needs.
    std::string text = head + c.text;
    if (std::string(c.name) != "dims" && std::string(c.name) != "type" &&
        std::string(c.name) != "negative" && std::string(c.name) != "huge") {
      text += box;
    }
    if (std::string(c.name) != "count") text += at;
    const std::string path = write(std::string(c.name) + ".yaml", text);
    const std::string error = errorOf(path);
    EXPECT_EQ(error.rfind(path + ":", 0), 0u) << c.name << ": " << error;
    EXPECT_NE(error.find(c.message), std::string::npos) << c.name << ": " << error;
  }
}

}  // namespace
}  // namespace multigoal::collision

#include "multigoal/collision/scene.h"

#include <set>

#include "multigoal/core/errors.h"
#include "multigoal/core/yaml_reader.h"

namespace multigoal::collision {

int Scene::find(const std::string& id) const {
  for (std::size_t i = 0; i < objects.size(); ++i) {
    if (objects[i].id == id) return static_cast<int>(i);
  }
  return -1;
}

Scene readScene(const YamlFile& file, const YamlNode& node, const std::string& where) {
  Scene scene;
  if (node["name"]) scene.name = file.text(node["name"], where + "name");
  const YamlNode objects = file.required(node, where, "objects");
  if (!objects.isSequence()) file.fail(objects, where + "objects", "expected a list of objects");
  std::set<std::string> ids;
  for (std::size_t i = 0; i < objects.size(); ++i) {
    const YamlNode item = objects[i];
    const std::string at = where + "objects[" + std::to_string(i) + "]";
    SceneObject object;
    object.id = file.text(file.required(item, at, "id"), at + ".id");
    const std::string named = where + "object '" + object.id + "'";
    if (!ids.insert(object.id).second) file.fail(item, named, "duplicate id");
    const PlacedShape placed = readPlacedShape(file, item, named);
    object.shape = placed.shape;
    object.X_WS = placed.pose;
    scene.objects.push_back(object);
  }
  return scene;
}

Scene loadSceneYaml(const std::string& path) {
  const YamlFile file(path);
  return readScene(file, file.root(), "");
}

namespace {

bool isMoveItText(const std::string& path) {
  return path.size() > 6 && path.compare(path.size() - 6, 6, ".scene") == 0;
}

bool isMoveItYaml(const YamlFile& file) { return file.root().isMap() && file.root()["world"]; }

}  // namespace

Scene loadScene(const std::string& path) {
  if (isMoveItText(path)) return loadMoveItScene(path);
  const YamlFile file(path);
  if (isMoveItYaml(file)) return readMoveItPlanningScene(file, file.root());
  return readScene(file, file.root(), "");
}

AllowedCollisionMatrix loadAllowedCollisionMatrix(const std::string& path) {
  if (isMoveItText(path)) return {};
  const YamlFile file(path);
  return isMoveItYaml(file) ? readAllowedCollisionMatrix(file, file.root())
                            : AllowedCollisionMatrix{};
}

bool isMoveItScene(const std::string& path) {
  return isMoveItText(path) || isMoveItYaml(YamlFile(path));
}

}  // namespace multigoal::collision

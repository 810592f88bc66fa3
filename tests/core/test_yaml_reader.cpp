#include "multigoal/core/yaml_reader.h"

#include <gtest/gtest.h>

#include <sys/stat.h>
#include <filesystem>
#include <fstream>
#include <functional>

#include "multigoal/core/errors.h"
#include "scratch_dir.h"

namespace multigoal {
namespace {

std::string writeTemp(const std::string& name, const std::string& content) {
  const auto path = multigoal::tests::scratchDir() / ("yaml_" + name);
  std::ofstream(path) << content;
  return path.string();
}

std::string errorOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const DataError& e) {
    return e.what();
  }
  return "";
}

TEST(YamlFile, ReportsFileLineAndKey) {
  const std::string path = writeTemp("bad_number.yaml", "a: 1\nb:\n  c: abc\n");
  const YamlFile file(path);
  const std::string message = errorOf(
      [&] { file.number(file.required(file.required(file.root(), "", "b"), "b", "c"), "b.c"); });
  EXPECT_EQ(message, path + ":3: b.c: expected a number, got 'abc'");
}

TEST(YamlFile, MissingKeyAndWrongCount) {
  const std::string path = writeTemp("count.yaml", "v: [1, 2]\n");
  const YamlFile file(path);
  EXPECT_EQ(errorOf([&] { file.required(file.root(), "", "w"); }), path + ":1: missing key 'w'");
  EXPECT_EQ(errorOf([&] { file.vector(file.root()["v"], "v", 3); }),
            path + ":1: v: expected 3 numbers, got 2");
}

// Issue 32: a second document was silently ignored; it is refused at its line. The empty ones
// `ros2 topic echo` writes after a message ("---") hold nothing and are read past.
TEST(YamlFile, ASecondDocumentIsRefusedAnEmptyOneIsNot) {
  const std::string two = writeTemp("two.yaml", "a: 1\n---\nb: 2\n");
  EXPECT_EQ(errorOf([&] { YamlFile file(two); }),
            two + ":2: a second YAML document; a file holds one");
  const std::string echoed = writeTemp("echoed.yaml", "a: 1\n---\n");
  EXPECT_EQ(errorOf([&] { YamlFile file(echoed); }), "");
}

TEST(YamlFile, SyntaxErrorHasLine) {
  const std::string path = writeTemp("syntax.yaml", "a: 1\nb: [1, 2\nc: 3\n");
  const std::string message = errorOf([&] { YamlFile file(path); });
  EXPECT_EQ(message.rfind(path + ":", 0), 0u) << message;
  EXPECT_NE(message.find(":3:"), std::string::npos) << message;
}

// Issue 15: the first of two equal keys was answered; the second was ignored silently.
TEST(YamlFile, RepeatedKeysAreRefusedWithBothLines) {
  const std::string top = writeTemp("repeated.yaml", "name: a\nrobot: ur5\nrobot: ur10\n");
  EXPECT_EQ(errorOf([&] { YamlFile file(top); }),
            top + ":3: key 'robot' is repeated (first on line 2)");
  const std::string nested = writeTemp("nested.yaml", "q:\n  - {id: a, start: [1], start: [2]}\n");
  EXPECT_EQ(errorOf([&] { YamlFile file(nested); }),
            nested + ":2: key 'start' is repeated (first on line 2)");
  // The same key in two maps is not a repeat.
  EXPECT_EQ(errorOf([&] { YamlFile file(writeTemp("two.yaml", "a: {x: 1}\nb: {x: 2}\n")); }), "");
}

TEST(YamlFile, DeepNestingSaysWhatItIs) {
  const std::string path =
      writeTemp("deep.yaml", "name: " + std::string(5000, '[') + std::string(5000, ']') + "\n");
  const std::string message = errorOf([&] { YamlFile file(path); });
  EXPECT_EQ(message.rfind(path + ":1: nested ", 0), 0u) << message;
  EXPECT_NE(message.find("levels deep, more than the YAML parser allows"), std::string::npos)
      << message;
}

// Aliases of aliases ("a billion laughs": 10^9 nodes from a few hundred bytes) and a FIFO are
// refused at once rather than walked for ever or waited on; the aliases a person writes load.
TEST(YamlFile, ExpandingAliasesAndFifosAreRefused) {
  std::string laughs = "a0: &a0 [x, x, x, x, x, x, x, x, x, x]\n";
  for (int i = 1; i < 10; ++i) {
    const std::string prev = "*a" + std::to_string(i - 1);
    laughs += "a" + std::to_string(i) + ": &a" + std::to_string(i) + " [" + prev;
    for (int k = 1; k < 10; ++k) laughs += ", " + prev;
    laughs += "]\n";
  }
  const std::string path = writeTemp("laughs.yaml", laughs);
  EXPECT_NE(errorOf([&] { YamlFile f(path); }).find("aliases expand"), std::string::npos);
  std::filesystem::remove(path);
  EXPECT_NO_THROW(YamlFile(writeTemp("aliases.yaml", "a: &p [1, 2, 3]\nb: [*p, *p, *p]\n")));

  const std::string fifo = (multigoal::tests::scratchDir() / "yaml_fifo.yaml").string();
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  EXPECT_EQ(errorOf([&] { YamlFile f(fifo); }), fifo + ": is not a regular file");
  std::filesystem::remove(fifo);
}

// The compact document answers as a node tree would: kinds, sizes, lines, missing keys and
// indices as undefined nodes, an alias as its anchor's node.
TEST(YamlFile, NodesAnswerWhatTheirTextHolds) {
  const std::string path = writeTemp("nodes.yaml",
                                     "name: a\n"
                                     "empty:\n"
                                     "list: &l [1, 'two', {k: v}]\n"
                                     "again: *l\n"
                                     "map:\n"
                                     "  x: ~\n"
                                     "  y: \"null\"\n");
  const YamlFile file(path);
  const YamlNode root = file.root();
  ASSERT_TRUE(root.isMap());
  EXPECT_EQ(root.size(), 5u);
  EXPECT_EQ(root["name"].scalar(), "a");
  EXPECT_EQ(root["name"].line(), 1);
  EXPECT_TRUE(root["empty"].isNull());
  EXPECT_FALSE(root["absent"]);
  // A lookup in a scalar is a reader's mistake on unchecked data: an error, as in yaml-cpp.
  EXPECT_EQ(errorOf([&] { (void)root["name"]["x"]; }),
            path + ":1: expected a map or a list (looking up 'x'), got a scalar");
  EXPECT_FALSE(root["empty"]["x"]);
  const YamlNode list = root["list"];
  ASSERT_TRUE(list.isSequence());
  EXPECT_EQ(list.size(), 3u);
  EXPECT_EQ(list.line(), 3);
  EXPECT_EQ(list[1].scalar(), "two");
  EXPECT_EQ(list[2]["k"].scalar(), "v");
  EXPECT_FALSE(list[3]);
  EXPECT_FALSE(list["0"]);
  EXPECT_EQ(root["again"].size(), 3u);
  EXPECT_EQ(root["again"][2]["k"].scalar(), "v");
  EXPECT_TRUE(root["map"]["x"].isNull());
  EXPECT_TRUE(root["map"]["y"].isScalar());
  EXPECT_EQ(root["map"]["y"].line(), 7);
  EXPECT_EQ(errorOf([&] { file.required(root["map"], "map", "x"); }),
            path + ":6: map: missing key 'x'");
  // An alias inside the node it names would make a cycle for every reader to walk.
  const std::string cycle = writeTemp("cycle.yaml", "a: &c [1, *c]\n");
  EXPECT_EQ(errorOf([&] { YamlFile f(cycle); }),
            cycle + ":1: an alias refers to a node that holds it");
  // A map with many keys: the repeat found is still the first in the file.
  std::string many;
  for (int i = 0; i < 40; ++i)
    many += "k" + std::to_string(i % 30) + ": " + std::to_string(i) + "\n";
  const std::string wide = writeTemp("wide.yaml", many);
  EXPECT_EQ(errorOf([&] { YamlFile f(wide); }),
            wide + ":31: key 'k0' is repeated (first on line 1)");
}

TEST(YamlFile, MissingFileAndNonFiniteAngle) {
  EXPECT_EQ(errorOf([] { YamlFile file("/nonexistent/x.yaml"); }),
            "/nonexistent/x.yaml: cannot open file");
  const std::string directory = multigoal::tests::scratchDir().string();
  EXPECT_EQ(errorOf([&] { YamlFile file(directory); }), directory + ": is a directory, not a file");
  const std::string path = writeTemp("angles.yaml", "v: [pi, .nan]\n");
  const YamlFile file(path);
  EXPECT_NE(errorOf([&] { file.vector(file.root()["v"], "v", 2, true); }).find("v[1]"),
            std::string::npos);
}

}  // namespace
}  // namespace multigoal

#include "io/json_io.h"

#include <gtest/gtest.h>

#include <limits>
#include <set>
#include <stdexcept>
#include <string>

#include "scratch_dir.h"

namespace quartet {
namespace {

using test::ScratchDir;

TEST(JsonIo, WritesPrettyJsonWithNonFiniteAsNull) {
  ScratchDir dir;
  nlohmann::json value = {{"spp", 64},
                          {"mse", std::numeric_limits<double>::quiet_NaN()},
                          {"peak", std::numeric_limits<double>::infinity()},
                          {"name", "cornell"}};
  writeJson(dir / "out.json", value, Overwrite::No);
  std::string text = test::readFileText(dir / "out.json");
  EXPECT_NE(text.find("\n  \"spp\": 64"), std::string::npos) << text;
  EXPECT_EQ(text.back(), '\n');
  nlohmann::json read = readJson(dir / "out.json");
  EXPECT_EQ(read["spp"], 64);
  EXPECT_TRUE(read["mse"].is_null());
  EXPECT_TRUE(read["peak"].is_null());
  EXPECT_EQ(read["name"], "cornell");
  EXPECT_EQ(dir.listing(), (std::set<std::string>{"out.json"}));
}

TEST(JsonIo, InvalidUtf8IsReplacedNotFatal) {
  ScratchDir dir;
  nlohmann::json value = {{"path", std::string("bad\xff byte")}};
  EXPECT_NO_THROW(writeJson(dir / "out.json", value, Overwrite::No));
  EXPECT_NE(test::readFileText(dir / "out.json").find("\xEF\xBF\xBD"), std::string::npos);
}

TEST(JsonIo, OverwriteRules) {
  ScratchDir dir;
  writeJson(dir / "out.json", {{"a", 1}}, Overwrite::No);
  EXPECT_THROW(writeJson(dir / "out.json", {{"a", 2}}, Overwrite::No), std::runtime_error);
  EXPECT_EQ(readJson(dir / "out.json")["a"], 1);
  writeJson(dir / "out.json", {{"a", 3}}, Overwrite::Yes);
  EXPECT_EQ(readJson(dir / "out.json")["a"], 3);
}

TEST(JsonIo, ReadErrorsNameTheFile) {
  ScratchDir dir;
  test::writeFileText(dir / "bad.json", "{\"a\": ");
  for (const char* name : {"bad.json", "missing.json"}) {
    try {
      readJson(dir / name);
      ADD_FAILURE() << "no exception for " << name;
    } catch (const std::runtime_error& error) {
      std::string message = error.what();
      EXPECT_EQ(message.rfind((dir / name).string() + ": ", 0), 0u) << message;
      EXPECT_EQ(message.find('\n'), std::string::npos) << message;
    }
  }
}

}  // namespace
}  // namespace quartet

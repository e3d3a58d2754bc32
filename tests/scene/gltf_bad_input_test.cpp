// Malformed input: every file of tests/data/bad/ must fail with a one-line SceneError that
// names the file and the problem; random corruptions of valid files must never crash.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <limits>
#include <random>
#include <set>

#include "gltf_builder.h"
#include "scene/gltf_loader.h"
#include "scene/scene_error.h"

namespace quartet {
namespace {

namespace fs = std::filesystem;

struct BadFile {
  const char* name;
  const char* keyword;  // must appear in the message
};

// One line per file of tests/data/bad/ (README.md there says what each breaks).
constexpr BadFile kBadFiles[] = {
    {"empty.gltf", "file is empty"},
    {"truncated_json.gltf", "unexpected end of input"},
    {"not_json.gltf", "invalid literal"},
    {"root_not_object.gltf", "not a JSON object"},
    {"missing_asset.gltf", "\"asset\""},
    {"missing_bin.gltf", "missing.bin"},
    {"invalid_base64.gltf", "Failed to decode"},
    {"accessor_out_of_bounds.gltf", "out of bounds"},
    {"bufferview_out_of_buffer.gltf", "out of its buffer's bounds"},
    {"huge_count.gltf", "count 1000000000000"},
    {"index_out_of_range.gltf", "index 7"},
    {"points_mode.gltf", "mesh 0 'Dots' primitive 0 draws points"},
    {"lines_mode.gltf", "mesh 0 'Wire' primitive 0 draws lines"},
    {"nan_position.gltf", "NaN"},
    {"nonfinite_transform.gltf", "non-finite transform"},
    {"zero_quaternion.gltf", "zero quaternion"},
    {"unsupported_required_extension.gltf", "requires extension KHR_draco_mesh_compression"},
    {"no_triangles.gltf", "scene has no triangles"},
    {"no_lights.gltf", "scene has no lights"},
    {"cyclic_nodes.gltf", "cycle"},
    {"two_parents.gltf", "two parents"},
    {"bad_component_type.gltf", "component type 5127"},
    {"float_indices.gltf", "has FLOAT"},
    {"missing_position.gltf", "no POSITION"},
    {"missing_mesh.gltf", "mesh 7"},
    {"missing_scene.gltf", "default scene 5"},
    {"bad_byte_stride.gltf", "byteStride"},
    {"index_count_not_triangles.gltf", "multiple of 3"},
    {"unknown_light_type.gltf", "area"},
    {"sparse_accessor.gltf", "sparse"},
    {"undecodable_image.gltf", "image"},
    {"directory.gltf", "is a directory"},
    {"bad_magic.glb", "magic"},
    {"glb_length_mismatch.glb", "header length"},
    {"glb_version_1.glb", "version 1"},
    {"glb_truncated.glb", "shorter than the GLB header"},
    {"glb_buffer_too_long.glb", "byteLength"},
};

const std::string kBadDir = QUARTET_TEST_DATA_DIR "/bad";

class BadInput : public ::testing::TestWithParam<BadFile> {};

TEST_P(BadInput, ThrowsOneLineSceneErrorNamingFileAndProblem) {
  const BadFile& f = GetParam();
  const std::string path = kBadDir + "/" + f.name;
  ASSERT_TRUE(fs::exists(path)) << path << " missing: run tests/data/bad/generate.py";
  try {
    loadGltfScene(path);
    FAIL() << f.name << " loaded without error";
  } catch (const SceneError& e) {
    const std::string message = e.what();
    EXPECT_EQ(message.rfind(path + ": ", 0), 0u) << message;
    EXPECT_NE(message.find(f.keyword), std::string::npos)
        << "keyword '" << f.keyword << "' not in: " << message;
    EXPECT_EQ(message.find('\n'), std::string::npos) << message;
    EXPECT_EQ(message.find('\r'), std::string::npos) << message;
    EXPECT_LT(message.size(), path.size() + 400) << message;
  }
}

INSTANTIATE_TEST_SUITE_P(Corpus, BadInput, ::testing::ValuesIn(kBadFiles),
                         [](const ::testing::TestParamInfo<BadFile>& info) {
                           std::string name = info.param.name;
                           for (char& c : name)
                             if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
                           return name;
                         });

TEST(BadInputCorpus, EveryFileIsInTheTableAndThereAreAtLeastFifteen) {
  std::set<std::string> listed;
  for (const BadFile& f : kBadFiles) listed.insert(f.name);
  size_t files = 0;
  for (const auto& entry : fs::directory_iterator(kBadDir)) {
    const std::string name = entry.path().filename().string();
    if (name == "README.md" || name == "generate.py") continue;
    ++files;
    EXPECT_TRUE(listed.count(name)) << name << " is not in kBadFiles";
  }
  EXPECT_EQ(files, listed.size());
  EXPECT_GE(files, 15u);
}

TEST(BadInputCorpus, ReadmeListsEveryFile) {
  std::ifstream in(kBadDir + "/README.md");
  std::string readme((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  for (const BadFile& f : kBadFiles)
    EXPECT_NE(readme.find(std::string("`") + f.name + "`"), std::string::npos) << f.name;
}

TEST(BadInput, MissingFile) {
  const std::string path = kBadDir + "/does-not-exist.gltf";
  try {
    loadGltfScene(path);
    FAIL();
  } catch (const SceneError& e) {
    EXPECT_EQ(std::string(e.what()), path + ": file not found");
  }
}

// Problems that are easier to build than to ship: each must throw naming the problem.
void expectSceneError(const test::GltfBuilder& b, const std::string& name,
                      const std::string& keyword) {
  const std::string path = test::scratchDir(name) + "/scene.gltf";
  b.writeGltf(path);
  try {
    loadGltfScene(path);
    ADD_FAILURE() << name << " loaded without error";
  } catch (const SceneError& e) {
    EXPECT_NE(std::string(e.what()).find(keyword), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
  }
}

// NaN or infinite NORMALs are not bad input (the degenerate-geometry hard scene has them): each
// such vertex gets its geometric normal and the loader says how many it repaired. Texcoords stay
// strict.
TEST(BadInput, NonFiniteNormalsAreRepairedNonFiniteTexcoordsAreNot) {
  const float inf = std::numeric_limits<float>::infinity();
  test::GltfBuilder normals = test::litBuilder();
  int pos = normals.addPositions({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}});
  int nrm = normals.addVec3({{0, 1, 0}, {0, 0, std::nanf("")}, {inf, 0, 0}});
  normals.addNode({{"mesh", normals.addMesh({{"POSITION", pos}, {"NORMAL", nrm}})}});
  test::rootsAll(normals);
  const Scene repaired = test::load(normals, "nan-normal");
  ASSERT_EQ(repaired.normals.size(), 3u);
  test::expectVecNear(repaired.normals[0], {0, 1, 0});
  test::expectVecNear(repaired.normals[1], {0, 0, 1});
  test::expectVecNear(repaired.normals[2], {0, 0, 1});
  EXPECT_TRUE(
      test::hasWarningContaining(repaired, "repaired 2 zero, NaN or infinite vertex normals"));

  test::GltfBuilder uvs = test::litBuilder();
  pos = uvs.addPositions({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}});
  int uv = uvs.addVec2({{0, 0}, {inf, 0}, {0, 1}});
  uvs.addNode({{"mesh", uvs.addMesh({{"POSITION", pos}, {"TEXCOORD_0", uv}})}});
  test::rootsAll(uvs);
  expectSceneError(uvs, "inf-uv", "TEXCOORD_0) has a NaN or infinite value");
}

TEST(BadInput, UnnormalizedIntegerTexcoords) {
  test::GltfBuilder b = test::litBuilder();
  int pos = b.addPositions({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}});
  const uint8_t u8[6] = {0, 0, 1, 0, 0, 1};
  int uv = b.addAccessor(b.addBufferView(u8, sizeof(u8)), test::kUnsignedByte, 3, "VEC2");
  b.addNode({{"mesh", b.addMesh({{"POSITION", pos}, {"TEXCOORD_0", uv}})}});
  test::rootsAll(b);
  expectSceneError(b, "u8-uv", "not normalized");
}

TEST(BadInput, SelfParentAndMismatchedAttributeCounts) {
  test::GltfBuilder cycle = test::litBuilder();
  cycle.addNode({{"mesh", cycle.addQuadMesh()}, {"children", {1}}});
  cycle.setScene({0, 1});
  expectSceneError(cycle, "self-parent", "cycle");

  test::GltfBuilder counts = test::litBuilder();
  int pos = counts.addPositions({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}});
  int nrm = counts.addVec3({{0, 0, 1}, {0, 0, 1}});
  counts.addNode({{"mesh", counts.addMesh({{"POSITION", pos}, {"NORMAL", nrm}})}});
  test::rootsAll(counts);
  expectSceneError(counts, "counts", "NORMAL has 2 elements but POSITION has 3");
}

TEST(BadInput, WorldMatrixOverflowingFloat) {
  // Each scale is finite as a float; their product (1e40) is not.
  test::GltfBuilder b = test::litBuilder();
  int leaf = b.addNode({{"mesh", b.addQuadMesh()}, {"scale", {1e20, 1e20, 1e20}}});
  int root = b.addNode({{"children", {leaf}}, {"scale", {1e20, 1e20, 1e20}}});
  b.setScene({0, root});
  expectSceneError(b, "overflow", "non-finite transform");
}

std::vector<uint8_t> readBytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

void writeBytes(const std::string& path, const std::vector<uint8_t>& bytes) {
  std::ofstream out(path, std::ios::binary);
  out.write(reinterpret_cast<const char*>(bytes.data()),
            static_cast<std::streamsize>(bytes.size()));
}

// Corrupts a valid file many ways (byte overwrites, truncation, little-endian counts made
// huge); every load must end in a Scene or a SceneError — never a crash or another exception.
void fuzz(const std::string& validPath, const std::string& workPath, uint32_t seed) {
  const std::vector<uint8_t> valid = readBytes(validPath);
  ASSERT_NO_THROW(loadGltfScene(validPath));
  std::mt19937 rng(seed);
  size_t rejected = 0;
  constexpr int kTrials = 300;
  for (int trial = 0; trial < kTrials; ++trial) {
    std::vector<uint8_t> bytes = valid;
    switch (trial % 3) {
      case 0:
        for (int k = 0; k < 4; ++k) bytes[rng() % bytes.size()] = static_cast<uint8_t>(rng());
        break;
      case 1:
        bytes.resize(rng() % bytes.size());
        break;
      case 2: {
        size_t at = rng() % (bytes.size() - 4);
        for (size_t k = 0; k < 4; ++k) bytes[at + k] = k == 3 ? 0x7F : 0xFF;
        break;
      }
    }
    writeBytes(workPath, bytes);
    try {
      Scene s = loadGltfScene(workPath);
      for (uvec3 t : s.triangles) ASSERT_LT(glm::max(t.x, glm::max(t.y, t.z)), s.positions.size());
    } catch (const SceneError& e) {
      ++rejected;
      ASSERT_EQ(std::string(e.what()).find('\n'), std::string::npos) << e.what();
    } catch (const std::exception& e) {
      FAIL() << "trial " << trial << ": non-SceneError exception: " << e.what();
    }
  }
  // Truncations alone reject a third of the trials: the checks did run.
  EXPECT_GE(rejected, static_cast<size_t>(kTrials / 3));
}

test::GltfBuilder fuzzScene() {
  test::GltfBuilder b = test::litBuilder();
  int lamp = b.addMaterial({{"emissiveFactor", {1, 1, 1}}});
  b.addNode({{"mesh", b.addQuadMesh(lamp)}, {"rotation", {0, 0, 0, 1}}});
  b.add("cameras", {{"type", "perspective"}, {"perspective", {{"yfov", 0.8}, {"znear", 0.1}}}});
  b.addNode({{"camera", 0}, {"translation", {0, 0, 3}}});
  test::rootsAll(b);
  return b;
}

TEST(BadInput, CorruptedGlbNeverCrashes) {
  const std::string dir = test::scratchDir("fuzz-glb");
  fuzz(fuzzScene().writeGlb(dir + "/valid.glb"), dir + "/corrupt.glb", 12345u);
}

TEST(BadInput, CorruptedGltfNeverCrashes) {
  const std::string dir = test::scratchDir("fuzz-gltf");
  fuzz(fuzzScene().writeGltf(dir + "/valid.gltf"), dir + "/corrupt.gltf", 67890u);
}

}  // namespace
}  // namespace quartet

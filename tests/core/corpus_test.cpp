// The glTF validator's own test files (../shared/corpus): nothing crashes or hangs (this runs
// under ASan and UBSan in scripts/test); every file the validator calls invalid is rejected, or
// loads with a warning; a refusal's error names one of the objects the validator blames (the
// import stops at its first error), a load with warnings names every one; valid files load. Where skinlab is deliberately more lenient or stricter than the validator, the tables
// below say so and why.
#include <gtest/gtest.h>

#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "core/gltf/import.h"
#include "test_paths.h"

namespace skin {
namespace {

struct CorpusFile {
  std::string path;      // relative to the corpus folder
  std::string expected;  // valid / invalid
  std::string codes;     // the validator's error codes
};

// Invalid per the validator, but skinlab loads them without a word about what the validator
// objects to (`quiet`: no message may mention it), on purpose.
struct Lenient {
  std::string quiet;
  std::string why;
};
const std::map<std::string, Lenient> kLenient = {
    {"test/ext/KHR_mesh_quantization/data/primitive/unexpected_extension.gltf",
     {"KHR_mesh_quantization",
      "a KHR_mesh_quantization object on an accessor, where the extension defines none: harmless, ignored"}},
};

// Invalid per the validator and loaded with warnings, but some objects the validator blames
// get no word: these, and why.
struct PartlyNamed {
  std::set<std::string> unnamed;
  std::string why;
};
const std::map<std::string, PartlyNamed> kPartlyNamed = {
    {"test/base/data/image/invalid_data_uri_mime_type.gltf",
     {{"images[1]"},
      "a PNG declared as image/jpeg: the core keeps images encoded and the renderer decodes by content, so the "
      "declared mimeType is never compared with the bytes"}},
    {"test/base/data/mesh/invalid_indexed_attribute.gltf",
     {{"meshes[1]"},
      "bad attribute names inside morph targets: only POSITION, NORMAL and TANGENT targets are read, others are "
      "skipped unread"}},
};

// Invalid per the validator and reported, but the message cannot name the object.
const std::map<std::string, std::string> kUnnamed = {
    {"test/base/data/node/infinite_transform.gltf",
     "the JSON parser stops at the number 1e309 (too large for a double) before any object is known"},
};

// Valid per the validator, but skinlab refuses them, on purpose or because tinygltf does.
const std::map<std::string, std::string> kStricter = {
    {"test/base/data/accessor/unknown_type.gltf",
     "an accessor type outside the spec's list ('NotaVEC3'): nothing could read it"},
    {"test/base/data/buffer/data_uri.glb",
     "a data URI without ';base64' ('data:application/gltf-buffer,0'): tinygltf decodes base64 URIs only"},
    {"test/base/data/buffer/non_relative_uri.gltf",
     "an http:// buffer: skinlab reads only files in the model's folder and never goes to the network"},
    {"test/base/data/mesh/valid.gltf",
     "index data in an accessor without a bufferView (zeros): tinygltf requires a bufferView for indices"},
};

std::vector<CorpusFile> readIndex() {
  std::ifstream in(test::corpusDir() + "/INDEX.tsv");
  std::vector<CorpusFile> out;
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#' || line.rfind("path\t", 0) == 0) continue;
    std::stringstream ss(line);
    std::string path, category, expected, errors, warnings, codes;
    std::getline(ss, path, '\t');
    std::getline(ss, category, '\t');
    std::getline(ss, expected, '\t');
    std::getline(ss, errors, '\t');
    std::getline(ss, warnings, '\t');
    std::getline(ss, codes, '\t');
    if (expected == "valid" || expected == "invalid") out.push_back({path, expected, codes});
  }
  return out;
}

// "/accessors/3/byteOffset" -> "accessors[3]"; "" for pointers that name no object.
std::string objectOf(const std::string& pointer) {
  std::vector<std::string> parts;
  std::stringstream ss(pointer);
  std::string p;
  while (std::getline(ss, p, '/'))
    if (!p.empty()) parts.push_back(p);
  if (parts.size() >= 2 && std::isdigit(static_cast<unsigned char>(parts[1][0])))
    return parts[0] + "[" + parts[1] + "]";
  if (parts.size() == 1) return parts[0];
  return "";
}

// Objects the validator reports errors on (severity 0).
std::set<std::string> offendingObjects(const std::string& path) {
  std::ifstream in(test::corpusDir() + "/" + path + ".report.json");
  std::set<std::string> out;
  auto doc = nlohmann::json::parse(in, nullptr, false);
  if (doc.is_discarded()) return out;
  for (const auto& m : doc["issues"]["messages"])
    if (m.value("severity", 9) == 0 && m.contains("pointer")) {
      std::string o = objectOf(m["pointer"].get<std::string>());
      if (!o.empty()) out.insert(o);
    }
  return out;
}

void PrintTo(const CorpusFile& f, std::ostream* os) { *os << f.path; }

class Corpus : public ::testing::TestWithParam<CorpusFile> {};

TEST_P(Corpus, BehavesAsTheValidatorSays) {
  const CorpusFile& f = GetParam();
  const std::string file = f.path.substr(f.path.rfind('/') + 1);
  Warnings warnings;
  auto model = importGltf(test::corpusDir() + "/" + f.path, warnings);
  std::vector<std::string> messages = warnings.items;
  if (!model.ok()) messages.push_back(model.error().message);
  for (const auto& m : messages) EXPECT_EQ(m.rfind(file + ": ", 0), 0u) << "message does not name the file: " << m;

  if (f.expected == "valid") {
    if (kStricter.count(f.path)) {
      EXPECT_FALSE(model.ok()) << "listed as refused on purpose, but it loads now: update kStricter";
      return;
    }
    EXPECT_TRUE(model.ok()) << model.error().message;
    return;
  }
  if (auto lenient = kLenient.find(f.path); lenient != kLenient.end()) {
    EXPECT_TRUE(model.ok()) << "listed as loaded on purpose, but refused now: update kLenient: " << model.error().message;
    for (const auto& m : messages)
      EXPECT_EQ(m.find(lenient->second.quiet), std::string::npos) << "listed as lenient, but says so now: update kLenient: " << m;
    return;
  }
  ASSERT_FALSE(messages.empty()) << "invalid per the validator (" << f.codes << ") but no error or warning";
  const std::set<std::string> blamed = offendingObjects(f.path);
  std::string all;
  for (const auto& m : messages) all += m + "\n";
  if (kUnnamed.count(f.path)) {
    for (const auto& o : blamed) EXPECT_EQ(all.find(o), std::string::npos) << o << " is named now: update kUnnamed";
    return;
  }
  if (blamed.empty()) return;
  if (!model.ok()) {
    // The import stops at its first error: that error must name one of the objects the
    // validator blames (and it can name only one).
    const std::string& error = model.error().message;
    bool named = false;
    for (const auto& o : blamed) named = named || error.find(o) != std::string::npos;
    std::string list;
    for (const auto& o : blamed) list += " " + o;
    EXPECT_TRUE(named) << "the validator blames" << list << " (" << f.codes << "); skinlab's error names none: " << error;
    return;
  }
  // Loaded with warnings: nothing stopped the checks, so every blamed object gets a word (but
  // those kPartlyNamed lists, which must still be unnamed).
  const auto partly = kPartlyNamed.find(f.path);
  for (const auto& o : blamed) {
    const bool named = all.find(o) != std::string::npos;
    if (partly != kPartlyNamed.end() && partly->second.unnamed.count(o)) {
      EXPECT_FALSE(named) << o << " is named now: update kPartlyNamed";
      continue;
    }
    EXPECT_TRUE(named) << "the validator blames " << o << " (" << f.codes << "); skinlab said:\n" << all;
  }
}

INSTANTIATE_TEST_SUITE_P(Validator, Corpus, ::testing::ValuesIn(readIndex()),
                         [](const ::testing::TestParamInfo<CorpusFile>& info) {
                           std::string n = info.param.path.substr(std::string("test/").size());
                           for (char& c : n)
                             if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
                           return n;
                         });

TEST(CorpusIndex, ListsTheWholeCorpus) { EXPECT_GT(readIndex().size(), 200u); }

}  // namespace
}  // namespace skin

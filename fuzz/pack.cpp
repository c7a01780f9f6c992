// The seed encoder: `fuzz_pack OUT DOCUMENT` writes DOCUMENT (.gltf, .glb, .vrm) with every file
// beside it that the document names as one importer-fuzzer input (bundle.h). A document that
// names no file is written as it is. scripts/fuzz runs it over the shared models and corpus.
#include <filesystem>
#include <fstream>
#include <iostream>
#include <iterator>
#include <string>

#include "bundle.h"

namespace fs = std::filesystem;

namespace {

bool readFile(const fs::path& p, std::vector<unsigned char>& out) {
  std::ifstream in(p, std::ios::binary);
  if (!in) return false;
  out.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  return true;
}

// uris are percent-encoded: "my file.bin" may be written "my%20file.bin".
std::string percentEncoded(const std::string& s) {
  std::string out;
  for (char c : s) out += c == ' ' ? std::string("%20") : std::string(1, c);
  return out;
}

bool names(const std::string& document, const std::string& relative) {
  auto quoted = [&](const std::string& n) { return document.find("\"" + n + "\"") != std::string::npos; };
  return quoted(relative) || quoted(percentEncoded(relative)) || quoted("./" + relative);
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 3) {
    std::cerr << "usage: fuzz_pack OUT DOCUMENT\n";
    return 2;
  }
  const fs::path out = argv[1], document = argv[2];
  skin::fuzz::Bundle b;
  if (!readFile(document, b.document)) {
    std::cerr << "fuzz_pack: cannot read " << document << "\n";
    return 1;
  }
  const std::string text(b.document.begin(), b.document.end());  // a GLB's JSON chunk is in here too
  std::error_code ec;
  const fs::path folder = document.parent_path().empty() ? fs::path(".") : document.parent_path();
  for (auto it = fs::recursive_directory_iterator(folder, ec); !ec && it != fs::recursive_directory_iterator();
       it.increment(ec)) {
    if (it.depth() > 2 || !it->is_regular_file() || it->path() == document) continue;
    const std::string relative = it->path().lexically_relative(folder).generic_string();
    if (!names(text, relative)) continue;
    if (!readFile(it->path(), b.files[relative])) {
      std::cerr << "fuzz_pack: cannot read " << it->path() << "\n";
      return 1;
    }
  }
  std::vector<unsigned char> bytes = b.files.empty() ? b.document : skin::fuzz::encodeBundle(b);
  std::ofstream o(out, std::ios::binary);
  o.write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
  if (!o) {
    std::cerr << "fuzz_pack: cannot write " << out << "\n";
    return 1;
  }
  std::cout << out.string() << ": " << bytes.size() << " bytes, " << b.files.size() << " files\n";
  return 0;
}

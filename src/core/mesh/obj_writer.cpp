#include "core/mesh/obj_writer.h"

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <sys/stat.h>
#include <unistd.h>

#include "core/util/text.h"

namespace skin {

std::string formatObj(const Model& model, const std::vector<SkinnedDraw>& draws,
                      const std::vector<DeformedPrimitive>& deformed) {
  std::string s;
  s.reserve(1 << 16);
  s += "# skinlab bake\n";
  size_t base = 1;    // OBJ indices are 1-based over all v lines of the file
  size_t nbase = 1;
  for (size_t i = 0; i < draws.size(); ++i) {
    const SkinnedDraw& d = draws[i];
    const DeformedPrimitive& o = deformed[i];
    const Primitive& prim = model.meshes[model.nodes[d.node].mesh].primitives[d.primitive];
    s += "o node" + std::to_string(d.node) + "_prim" + std::to_string(d.primitive) + "\n";
    for (const auto& p : o.positions) s += "v " + formatG9(p.x) + " " + formatG9(p.y) + " " + formatG9(p.z) + "\n";
    for (const auto& n : o.normals) s += "vn " + formatG9(n.x) + " " + formatG9(n.y) + " " + formatG9(n.z) + "\n";
    const bool withNormals = !o.normals.empty();
    auto tris = prim.triangles();
    for (size_t t = 0; t + 2 < tris.size(); t += 3) {
      s += "f";
      for (int k = 0; k < 3; ++k) {
        s += " " + std::to_string(base + tris[t + k]);
        if (withNormals) s += "//" + std::to_string(nbase + tris[t + k]);
      }
      s += "\n";
    }
    base += o.positions.size();
    nbase += o.normals.size();
  }
  return s;
}

Status writeFileAtomic(const std::string& path, const std::string& contents) {
  namespace fs = std::filesystem;
  fs::path target(path);
  fs::path dir = target.has_parent_path() ? target.parent_path() : fs::path(".");
  std::string tmpl = (dir / ("." + target.filename().string() + ".tmp-XXXXXX")).string();
  std::vector<char> name(tmpl.begin(), tmpl.end());
  name.push_back(0);
  int fd = mkstemp(name.data());
  if (fd < 0) return Error{path + ": cannot create a temporary file in " + dir.string() + ": " + std::strerror(errno)};
  size_t done = 0;
  while (done < contents.size()) {
    ssize_t n = ::write(fd, contents.data() + done, contents.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      int e = errno;
      ::close(fd);
      ::unlink(name.data());
      return Error{path + ": write failed: " + std::strerror(e)};
    }
    done += static_cast<size_t>(n);
  }
  if (::fsync(fd) != 0 || ::close(fd) != 0) {
    int e = errno;
    ::unlink(name.data());
    return Error{path + ": flushing failed: " + std::strerror(e)};
  }
  // The temporary file is created 0600; give it the usual permissions before it appears.
  ::chmod(name.data(), 0644);
  // For the test that a process killed between writing and renaming leaves the target intact.
  if (const char* crash = std::getenv("SKINLAB_TEST_DIE_BEFORE_RENAME"); crash && *crash == '1') ::_exit(86);
  if (std::rename(name.data(), path.c_str()) != 0) {
    int e = errno;
    ::unlink(name.data());
    return Error{path + ": cannot rename the temporary file into place: " + std::strerror(e)};
  }
  return Ok{};
}

}  // namespace skin

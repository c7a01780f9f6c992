#include "app/autosave.h"

#include <chrono>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "app/settings.h"
#include "app/viewer_state.h"
#include "core/gltf/export.h"
#include "core/gltf/save_edited.h"
#include "core/mesh/obj_writer.h"

namespace skin::app {
namespace fs = std::filesystem;
namespace {

// One copy per source file: the name carries a hash of its full path.
std::string stemFor(const std::string& path) {
  const std::string key = path.empty() ? "built-in candy wrapper" : fs::absolute(path).lexically_normal().string();
  std::string name = path.empty() ? "candy_wrapper" : fs::path(path).stem().string();
  for (char& c : name)
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '-' && c != '_') c = '_';
  return name + "-" + std::to_string(std::hash<std::string>{}(key) % 1000000007u);
}

}  // namespace

std::string autosaveFolder() { return configFolder() + "/autosave"; }

namespace {

Status writeCopy(const Model& model, const std::string& path, const SourceFile* source) {
  std::error_code ec;
  fs::create_directories(autosaveFolder(), ec);
  const std::string base = autosaveFolder() + "/" + stemFor(path);
  // From the source as loaded: a file changed on disk since does not mix into the copy.
  Status st = path.empty() ? exportGltf(model, base + ".glb")
              : source     ? saveEdited(*source, model, base + ".glb")
                           : saveEdited(path, model, base + ".glb");
  if (!st) return st;
  const std::time_t now = std::time(nullptr);
  char when[64];
  std::strftime(when, sizeof when, "%Y-%m-%d %H:%M:%S", std::localtime(&now));
  nlohmann::ordered_json note = {{"source", path.empty() ? "" : fs::absolute(path).lexically_normal().string()},
                                 {"saved", when}};
  return writeFileAtomic(base + ".json", note.dump(2) + "\n");
}

void noteOutcome(ViewerState& s, const Status& st) {
  s.autosaveNote = st ? "autosaved" : "autosave failed: " + st.error().message;
}

}  // namespace

Status autosave(ViewerState& s) {
  finishAutosave(s);  // the newer copy is the one that stays
  return writeCopy(s.doc.model, s.path, s.source.get());
}

AutosaveJob::AutosaveJob(std::shared_ptr<const Model> model, std::string path, std::shared_ptr<const SourceFile> source)
    : model_(std::move(model)), path_(std::move(path)), source_(std::move(source)) {
  thread_ = std::thread([this] {
    status_ = writeCopy(*model_, path_, source_.get());
    done_.store(true);
  });
}

AutosaveJob::~AutosaveJob() { wait(); }

void AutosaveJob::wait() {
  if (thread_.joinable()) thread_.join();
}

void startAutosave(ViewerState& s) {
  pollAutosave(s);
  if (s.autosaveJob) return;  // one at a time: the next is due in a minute
  s.autosaveJob = std::make_shared<AutosaveJob>(sharedModel(s), s.path, s.source);
}

void pollAutosave(ViewerState& s) {
  if (!s.autosaveJob || !s.autosaveJob->done()) return;
  s.autosaveJob->wait();
  noteOutcome(s, s.autosaveJob->status());
  s.offThread.release(std::move(s.autosaveJob));  // it may hold the last copy of an old snapshot
}

void finishAutosave(ViewerState& s) {
  if (!s.autosaveJob) return;
  s.autosaveJob->wait();
  pollAutosave(s);
}

std::vector<Recovery> findRecoveries() {
  std::vector<Recovery> out;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(autosaveFolder(), ec)) {
    if (e.path().extension() != ".json") continue;
    std::ifstream in(e.path());
    std::stringstream ss;
    ss << in.rdbuf();
    auto j = nlohmann::json::parse(ss.str(), nullptr, false);
    fs::path copy = e.path();
    copy.replace_extension(".glb");
    if (j.is_discarded() || !j.is_object() || !fs::exists(copy, ec)) continue;
    out.push_back({copy.string(), j.value("source", std::string()), j.value("saved", std::string())});
  }
  return out;
}

void removeRecovery(const Recovery& r) {
  std::error_code ec;
  fs::remove(r.copy, ec);
  fs::path note = r.copy;
  note.replace_extension(".json");
  fs::remove(note, ec);
}

void removeAutosaveOf(ViewerState& s, const std::string& path) {
  finishAutosave(s);
  const std::string base = autosaveFolder() + "/" + stemFor(path);
  removeRecovery({base + ".glb", "", ""});
}

}  // namespace skin::app

#pragma once
// Autosave of unsaved weight edits: a copy of the painted model in the config folder's
// autosave/ folder (with a note naming the file it came from), written at an interval while
// edits are unsaved, removed once they are saved or discarded, and offered for recovery at the
// next start.
#include <atomic>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "core/util/result.h"

namespace skin {
struct Model;
struct SourceFile;
}  // namespace skin

namespace skin::app {

struct ViewerState;

struct Recovery {
  std::string copy;    // the autosaved .glb
  std::string source;  // the file it was painted from ("" for the built-in rig)
  std::string saved;   // when, as local time text
};

std::string autosaveFolder();
// Writes the copy for the open model now, on this thread (the source is untouched).
Status autosave(ViewerState& s);

// The same on a thread of its own, from the document's shared snapshot (sharedModel): at 1M
// vertices writing the copy takes about a second, which the UI thread would otherwise spend
// every minute while edits are unsaved. One at a time; its outcome lands in s.autosaveNote
// when it is polled.
void startAutosave(ViewerState& s);
void pollAutosave(ViewerState& s);  // a finished one's outcome into s.autosaveNote
void finishAutosave(ViewerState& s);  // waits for one that runs (before its copy is removed)

class AutosaveJob {
 public:
  AutosaveJob(std::shared_ptr<const Model> model, std::string path, std::shared_ptr<const SourceFile> source);
  ~AutosaveJob();  // waits: a half-written copy is never left behind
  AutosaveJob(const AutosaveJob&) = delete;
  AutosaveJob& operator=(const AutosaveJob&) = delete;
  bool done() const { return done_.load(); }
  void wait();
  const Status& status() const { return status_; }  // after done()

 private:
  std::shared_ptr<const Model> model_;
  std::string path_;
  std::shared_ptr<const SourceFile> source_;
  Status status_ = Ok{};
  std::atomic<bool> done_{false};
  std::thread thread_;
};
// The copies a crash or a quit left behind.
std::vector<Recovery> findRecoveries();
void removeRecovery(const Recovery& r);
// The copy for the model at `path` ("" for the built-in rig), if any: after a save there is none
// (an autosave still writing is waited for first, so that it cannot put the copy back).
void removeAutosaveOf(ViewerState& s, const std::string& path);

}  // namespace skin::app

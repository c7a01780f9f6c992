#pragma once
// The viewer's named actions (after Blender's operators): one table that script `command`
// lines, keyboard shortcuts, menus and panel buttons call by name, and one table of named
// queries behind script `expect` and `waitfor`. Adding an action or a query is one entry.
#include <functional>
#include <string>
#include <vector>

#include "app/panels/panels.h"
#include "app/ui_state.h"
#include "app/viewer_state.h"
#include "core/paint/influences.h"
#include "core/util/result.h"

namespace skin::app {

// What only the window can do (upload a model to the GPU, close itself, ...). Tests without a
// window pass none, and the actions that need it say so.
class ViewerHost {
 public:
  virtual ~ViewerHost() = default;
  virtual bool openModel(const std::string& path) = 0;  // the error stays in the state
  virtual void quit() = 0;                               // ends the viewer after this frame
  virtual bool asksBeforeQuitting() const = 0;           // false for a script's own quit
  virtual void dropFile(const std::string& path) = 0;   // as a file dropped on the window
  virtual void closeWindow() = 0;                       // as the window's close button
  virtual void autosaveNow() = 0;
  virtual void saveSettings() = 0;
  virtual bool realInput() const = 0;
  virtual void setRealInput(bool on) = 0;
  virtual std::string windowSize() const = 0;  // "WxH"
};

struct ActionContext {
  ViewerState& s;
  UiState& ui;  // the panels' state, the viewports as laid out, what scripts marked
  ViewerHost* host = nullptr;
};

struct Action {
  std::string name;      // "select": what scripts, shortcuts and menus call
  std::string argument;  // what it takes, for help and errors ("JOINT", "on|off", "" for nothing)
  std::string help;
  bool undoable;         // records one step in the history when it changes something
  std::function<Status(ActionContext&, const std::string& argument)> apply;
  bool needsWindow = false;  // needs the host: asked for without one, it waits for the frame loop
};

const std::vector<Action>& actions();
const Action* findAction(const std::string& name);
// Runs an action by name; an unknown name or a bad argument is an error naming what was expected.
Status runAction(ActionContext& c, const std::string& name, const std::string& argument = "");
// What panels and shortcuts call: runs the action now, or (one that needs the window, asked
// for without it) queues it in s.deferred for the frame loop.
Status requestAction(ActionContext& c, const std::string& name, const std::string& argument = "");
// The frame loop: runs what was queued, in order.
void runDeferredActions(ActionContext& c);

struct Query {
  std::string name;      // "selected"; `weight:JOINT:VERTEX` is the query "weight" with "JOINT:VERTEX"
  std::string help;
  std::function<std::string(ActionContext&, const std::string& argument)> get;
};

const std::vector<Query>& queries();
// The value of a query as scripts compare it ("unknown state 'x'" for a name with no entry).
std::string runQuery(ActionContext& c, const std::string& nameAndArgument);

}  // namespace skin::app

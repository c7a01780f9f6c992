// The binding entries of the viewer's action table: `bind NODE SKIN METHOD` and `cancel-bind`.
#include <sstream>

#include "app/action_arguments.h"
#include "app/binding.h"
#include "core/util/text.h"
#include "core/weights/methods.h"

namespace skin::app {

using namespace args;

std::vector<Action> bindingActions() {
  using C = ActionContext;
  using A = const std::string&;
  return {
      {"bind", "NODE SKIN " + weights::autoWeightsMethodIds(),
       "bind an unskinned mesh node to a skin with automatic weights (a worker thread; one undo step)", true,
       [](C& c, A a) -> Status {
         // The node's name may hold spaces: the skin and the method are the last two words.
         std::istringstream in(a);
         std::vector<std::string> words;
         for (std::string w; in >> w;) words.push_back(w);
         if (words.size() < 3) return Error{"bind needs NODE SKIN METHOD"};
         std::string node = words[0];
         for (size_t k = 1; k + 2 < words.size(); ++k) node += " " + words[k];
         int skin = 0;
         if (!parseIndex(words[words.size() - 2], skin)) return Error{"bind needs a skin index, not '" + words[words.size() - 2] + "'"};
         const int n = findNode(c.s, node);
         if (n < 0) return Error{"bind: no node '" + node + "'"};
         return startBind(c.s, n, skin, words.back());
       }},
      {"cancel-bind", "", "cancel the binding being computed", false,
       [](C& c, A) -> Status {
         cancelBind(c.s);
         return Ok{};
       }},
  };
}

}  // namespace skin::app

#pragma once
// New binary data a save adds to a glTF document: one blob of bytes, bufferViews over it and
// accessors over those. The blob's buffer (its own, or the tail of a GLB's BIN chunk) is only
// known at the end of the save, and the accessors' indices only once they are appended after the
// document's own, so whatever names a new accessor is recorded as a JSON pointer and filled in
// by writeInto(). Shared by the skin data and the animations saveEdited writes.
#include <cstddef>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace skin {

class NewData {
 public:
  using Json = nlohmann::ordered_json;

  // A view over a copy of `length` bytes, 4-byte aligned. Identical bytes with the same target
  // share one view (primitives sharing their vertices, samplers sharing their key times).
  // target: 34962 ARRAY_BUFFER, 34963 ELEMENT_ARRAY_BUFFER, 0 none (animation data).
  size_t addView(const void* data, size_t length, int target);
  // An accessor over a whole view. The same view, component type and count give the same one.
  size_t addAccessor(size_t view, int componentType, size_t count, const std::string& type,
                     Json min = nullptr, Json max = nullptr);
  // Float data (count elements of `components` floats) as a new view and accessor; `bounds`
  // writes min and max (POSITION and animation inputs must have them).
  size_t addFloats(const float* data, size_t count, int components, const std::string& type, int target, bool bounds);
  // `where` in the document will name new accessor `accessor`.
  void refer(const std::string& where, size_t accessor) { refs_.push_back({Json::json_pointer(where), accessor}); }

  bool empty() const { return blob_.empty(); }
  std::vector<unsigned char>& blob() { return blob_; }
  // Appends the views (into buffer `buffer`, at `base` + their offset in the blob) and the
  // accessors to `doc`, and fills in every reference recorded.
  void writeInto(Json& doc, size_t buffer, size_t base) const;

 private:
  struct View {
    size_t offset, length;
    int target;
  };
  struct Accessor {
    size_t view;
    int componentType;
    size_t count;
    std::string type;
    Json min, max;
  };
  struct Ref {
    Json::json_pointer where;
    size_t accessor;
  };
  std::vector<unsigned char> blob_;
  std::vector<View> views_;
  std::vector<Accessor> accessors_;
  std::vector<Ref> refs_;
};

}  // namespace skin

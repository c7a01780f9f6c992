#include "core/gltf/new_data.h"

#include <algorithm>

namespace skin {

size_t NewData::addView(const void* data, size_t length, int target) {
  const auto* p = static_cast<const unsigned char*>(data);
  for (size_t v = 0; v < views_.size(); ++v)
    if (views_[v].length == length && views_[v].target == target &&
        std::equal(p, p + length, blob_.begin() + static_cast<long>(views_[v].offset)))
      return v;
  while (blob_.size() % 4) blob_.push_back(0);
  views_.push_back({blob_.size(), length, target});
  blob_.insert(blob_.end(), p, p + length);
  return views_.size() - 1;
}

size_t NewData::addAccessor(size_t view, int componentType, size_t count, const std::string& type, Json min, Json max) {
  for (size_t a = 0; a < accessors_.size(); ++a)
    if (accessors_[a].view == view && accessors_[a].componentType == componentType && accessors_[a].count == count &&
        accessors_[a].type == type && accessors_[a].min == min && accessors_[a].max == max)
      return a;
  accessors_.push_back({view, componentType, count, type, std::move(min), std::move(max)});
  return accessors_.size() - 1;
}

size_t NewData::addFloats(const float* data, size_t count, int components, const std::string& type, int target,
                          bool bounds) {
  Json min = nullptr, max = nullptr;
  if (bounds && count > 0) {
    min = Json::array();
    max = Json::array();
    for (int c = 0; c < components; ++c) {
      float lo = data[c], hi = data[c];
      for (size_t i = 0; i < count; ++i) lo = std::min(lo, data[i * components + c]), hi = std::max(hi, data[i * components + c]);
      min.push_back(lo);
      max.push_back(hi);
    }
  }
  const size_t view = addView(data, count * static_cast<size_t>(components) * sizeof(float), target);
  return addAccessor(view, 5126, count, type, std::move(min), std::move(max));
}

void NewData::writeInto(Json& doc, size_t buffer, size_t base) const {
  const size_t firstView = doc["bufferViews"].size();
  for (const auto& v : views_) {
    Json view{{"buffer", buffer}, {"byteOffset", base + v.offset}, {"byteLength", v.length}};
    if (v.target) view["target"] = v.target;
    doc["bufferViews"].push_back(std::move(view));
  }
  const size_t firstAccessor = doc["accessors"].size();
  for (const auto& a : accessors_) {
    Json acc{{"bufferView", firstView + a.view}, {"componentType", a.componentType}, {"count", a.count}, {"type", a.type}};
    if (!a.min.is_null()) acc["min"] = a.min, acc["max"] = a.max;
    doc["accessors"].push_back(std::move(acc));
  }
  for (const auto& r : refs_) doc[r.where] = firstAccessor + r.accessor;
}

}  // namespace skin

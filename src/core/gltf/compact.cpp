#include "core/gltf/compact.h"

#include <algorithm>
#include <set>

namespace skin {
namespace {

using Json = nlohmann::ordered_json;
using Bytes = std::vector<unsigned char>;

// Extensions whose objects name no accessor, bufferView or buffer (or whose references are
// handled below). Anything else keeps the whole file's data; see compact.h.
bool knownExtension(const std::string& name) {
  static const std::set<std::string> exact = {
      "KHR_draco_mesh_compression", "EXT_meshopt_compression", "KHR_meshopt_compression", "EXT_mesh_gpu_instancing",
      "KHR_lights_punctual",        "KHR_mesh_quantization",   "KHR_animation_pointer",   "KHR_xmp_json_ld",
      "KHR_xmp",                    "KHR_node_visibility",     "MSFT_lod",                "MSFT_texture_dds",
      "EXT_lights_image_based",
      "VRM",  // VRM 0.x: nodes, meshes, morph target and texture indices only
  };
  // Materials and textures name textures and images; VRM 1.0's name nodes, images, expressions.
  for (const char* prefix : {"KHR_materials_", "KHR_texture_", "EXT_texture_", "VRMC_"})
    if (name.rfind(prefix, 0) == 0) return true;
  return exact.count(name) > 0;
}

void collectExtensionNames(const Json& j, std::set<std::string>& out) {
  if (j.is_object()) {
    for (auto it = j.begin(); it != j.end(); ++it) {
      if (it.key() == "extras") continue;  // the application's own data
      if (it.key() == "extensions" && it.value().is_object())
        for (auto e = it.value().begin(); e != it.value().end(); ++e) out.insert(e.key());
      collectExtensionNames(it.value(), out);
    }
  } else if (j.is_array()) {
    for (const auto& e : j) collectExtensionNames(e, out);
  }
}

std::string firstUnknownExtension(const Json& doc) {
  std::set<std::string> names;
  for (const char* list : {"extensionsUsed", "extensionsRequired"})
    if (doc.contains(list) && doc[list].is_array())
      for (const auto& n : doc[list])
        if (n.is_string()) names.insert(n.get<std::string>());
  collectExtensionNames(doc, names);
  for (const auto& n : names)
    if (!knownExtension(n)) return n;
  return {};
}

// A JSON value holding an index into one of the arrays, and where it is for messages.
struct Slot {
  Json* value;
  std::string where;
};

bool isIndex(const Json& v) { return v.is_number_unsigned() || (v.is_number_integer() && v.get<int64_t>() >= 0); }

Json* member(Json& o, const char* key) { return o.is_object() && o.contains(key) ? &o[key] : nullptr; }

void slot(std::vector<Slot>& out, Json& o, const char* key, const std::string& where) {
  if (Json* v = member(o, key); v && isIndex(*v)) out.push_back({v, where + "." + key});
}

// Every member of an object that is an index (attributes, morph targets).
void slots(std::vector<Slot>& out, Json* o, const std::string& where) {
  if (!o || !o->is_object()) return;
  for (auto it = o->begin(); it != o->end(); ++it)
    if (isIndex(it.value())) out.push_back({&it.value(), where + "." + it.key()});
}

template <class F>
void each(Json& doc, const char* array, F f) {
  Json* a = member(doc, array);
  if (!a || !a->is_array()) return;
  for (size_t i = 0; i < a->size(); ++i) f((*a)[i], std::string(array) + "[" + std::to_string(i) + "]");
}

Json* extension(Json& o, const char* name) {
  Json* e = member(o, "extensions");
  return e ? member(*e, name) : nullptr;
}

std::vector<Slot> accessorSlots(Json& doc) {
  std::vector<Slot> out;
  each(doc, "meshes", [&](Json& mesh, const std::string& w) {
    Json* prims = member(mesh, "primitives");
    if (!prims || !prims->is_array()) return;
    for (size_t p = 0; p < prims->size(); ++p) {
      Json& prim = (*prims)[p];
      const std::string pw = w + ".primitives[" + std::to_string(p) + "]";
      slots(out, member(prim, "attributes"), pw + ".attributes");
      slot(out, prim, "indices", pw);
      // KHR_draco_mesh_compression.attributes are Draco attribute ids, not accessors.
      if (Json* targets = member(prim, "targets"); targets && targets->is_array())
        for (size_t t = 0; t < targets->size(); ++t) slots(out, &(*targets)[t], pw + ".targets[" + std::to_string(t) + "]");
    }
  });
  each(doc, "skins", [&](Json& skin, const std::string& w) { slot(out, skin, "inverseBindMatrices", w); });
  each(doc, "animations", [&](Json& anim, const std::string& w) {
    Json* samplers = member(anim, "samplers");
    if (!samplers || !samplers->is_array()) return;
    for (size_t s = 0; s < samplers->size(); ++s) {
      const std::string sw = w + ".samplers[" + std::to_string(s) + "]";
      slot(out, (*samplers)[s], "input", sw);
      slot(out, (*samplers)[s], "output", sw);
    }
  });
  each(doc, "nodes", [&](Json& node, const std::string& w) {
    if (Json* inst = extension(node, "EXT_mesh_gpu_instancing"))
      slots(out, member(*inst, "attributes"), w + ".extensions.EXT_mesh_gpu_instancing.attributes");
  });
  return out;
}

std::vector<Slot> viewSlots(Json& doc) {
  std::vector<Slot> out;
  each(doc, "accessors", [&](Json& a, const std::string& w) {
    slot(out, a, "bufferView", w);
    if (Json* sparse = member(a, "sparse")) {
      if (Json* i = member(*sparse, "indices")) slot(out, *i, "bufferView", w + ".sparse.indices");
      if (Json* v = member(*sparse, "values")) slot(out, *v, "bufferView", w + ".sparse.values");
    }
  });
  each(doc, "images", [&](Json& im, const std::string& w) { slot(out, im, "bufferView", w); });
  each(doc, "meshes", [&](Json& mesh, const std::string& w) {
    Json* prims = member(mesh, "primitives");
    if (!prims || !prims->is_array()) return;
    for (size_t p = 0; p < prims->size(); ++p)
      if (Json* draco = extension((*prims)[p], "KHR_draco_mesh_compression"))
        slot(out, *draco, "bufferView",
             w + ".primitives[" + std::to_string(p) + "].extensions.KHR_draco_mesh_compression");
  });
  return out;
}

// A byte range of a buffer: a bufferView itself, or its meshopt extension's compressed source.
struct Range {
  Json* object;  // holds buffer, byteOffset, byteLength
  std::string where;
};

// `source[i]`: the index view i had in the source, which messages name.
std::vector<Range> bufferRanges(Json& doc, const std::vector<size_t>& source) {
  std::vector<Range> out;
  size_t i = 0;
  each(doc, "bufferViews", [&](Json& bv, const std::string&) {
    const std::string w = "bufferViews[" + std::to_string(source[i++]) + "]";
    out.push_back({&bv, w});
    for (const char* ext : {"EXT_meshopt_compression", "KHR_meshopt_compression"})
      if (Json* m = extension(bv, ext)) out.push_back({m, w + ".extensions." + ext});
  });
  return out;
}

size_t arraySize(const Json& doc, const char* array) {
  return doc.contains(array) && doc[array].is_array() ? doc[array].size() : 0;
}

// Bytes of one element of an accessor, or 0 when this code does not size it (matrices of 1- and
// 2-byte components have padded columns; unknown types).
size_t elementSize(const Json& accessor) {
  const int component = accessor.value("componentType", 0);
  const size_t bytes = component == 5120 || component == 5121 ? 1 : component == 5122 || component == 5123 ? 2
                       : component == 5125 || component == 5126 ? 4 : 0;
  const std::string type = accessor.contains("type") && accessor["type"].is_string() ? accessor["type"].get<std::string>() : "";
  const size_t n = type == "SCALAR" ? 1 : type == "VEC2" ? 2 : type == "VEC3" ? 3 : type == "VEC4" ? 4
                   : type == "MAT2" ? 4 : type == "MAT3" ? 9 : type == "MAT4" ? 16 : 0;
  if (type.rfind("MAT", 0) == 0 && bytes < 4) return 0;
  return bytes * n;
}

uint64_t indexOr(const Json& o, const char* key, uint64_t otherwise) {
  return o.is_object() && o.contains(key) && isIndex(o[key]) ? o[key].get<uint64_t>() : otherwise;
}

// Trims each bufferView in a movable buffer to the bytes its accessors read (from the first
// to the last, the start rounded down to 4 so every offset keeps its alignment). A view shared by
// several accessors (CesiumMan packs JOINTS_0 and TEXCOORD_0 in one) would otherwise keep a
// replaced attribute's bytes. Views read whole (images, Draco, extensions) or by accessors this
// code cannot size stay as they are; so do gaps between accessors and interleaved bytes.
void trimViews(Json& doc, const std::vector<CompactBuffer>& buffers) {
  const size_t n = arraySize(doc, "bufferViews");
  struct Use {
    bool trimmable = true;
    uint64_t start = UINT64_MAX, end = 0;
    std::vector<Json*> offsets;  // objects whose byteOffset is relative to the view
  };
  std::vector<Use> use(n);
  for (size_t v = 0; v < n; ++v) {
    const Json& bv = doc["bufferViews"][v];
    const uint64_t b = indexOr(bv, "buffer", UINT64_MAX);
    if (b >= buffers.size() || !buffers[b].movable || bv.contains("extensions") || !bv.contains("byteLength") ||
        !isIndex(bv["byteLength"]))
      use[v].trimmable = false;
  }
  auto span = [&](uint64_t v, Json& holder, uint64_t length) {
    if (v >= n) return;
    if (holder.contains("byteOffset") && !isIndex(holder["byteOffset"])) {
      use[v].trimmable = false;
      return;
    }
    const uint64_t off = indexOr(holder, "byteOffset", 0);
    use[v].start = std::min(use[v].start, off);
    use[v].end = std::max(use[v].end, off + length);
    use[v].offsets.push_back(&holder);
  };
  auto whole = [&](uint64_t v) {
    if (v < n) use[v].trimmable = false;
  };
  each(doc, "accessors", [&](Json& a, const std::string&) {
    const size_t element = elementSize(a);
    const uint64_t count = indexOr(a, "count", 0);
    if (a.contains("bufferView")) {
      const uint64_t v = indexOr(a, "bufferView", UINT64_MAX);
      if (!element) whole(v);
      else if (count) {
        const uint64_t stride = v < n ? indexOr(doc["bufferViews"][v], "byteStride", element) : element;
        span(v, a, stride * (count - 1) + element);
      }
    }
    if (Json* sparse = member(a, "sparse")) {
      const uint64_t k = indexOr(*sparse, "count", 0);
      if (Json* i = member(*sparse, "indices")) {
        const int c = i->value("componentType", 0);
        const uint64_t size = c == 5121 ? 1 : c == 5123 ? 2 : c == 5125 ? 4 : 0;
        if (!size) whole(indexOr(*i, "bufferView", UINT64_MAX));
        else if (k) span(indexOr(*i, "bufferView", UINT64_MAX), *i, k * size);
      }
      if (Json* values = member(*sparse, "values")) {
        if (!element) whole(indexOr(*values, "bufferView", UINT64_MAX));
        else if (k) span(indexOr(*values, "bufferView", UINT64_MAX), *values, k * element);
      }
    }
  });
  for (const Slot& s : viewSlots(doc))
    if (s.where.find("accessors[") != 0) whole(s.value->get<uint64_t>());  // images, Draco
  for (size_t v = 0; v < n; ++v) {
    Use& u = use[v];
    Json& bv = doc["bufferViews"][v];
    if (!u.trimmable || u.offsets.empty()) continue;
    const uint64_t length = bv["byteLength"].get<uint64_t>();
    const uint64_t start = u.start & ~uint64_t(3);
    if (u.end > length || (start == 0 && u.end == length)) continue;
    bv["byteOffset"] = indexOr(bv, "byteOffset", 0) + start;
    bv["byteLength"] = u.end - start;
    if (start)
      for (Json* o : u.offsets) (*o)["byteOffset"] = indexOr(*o, "byteOffset", 0) - start;
  }
}

struct Kept {
  size_t dropped = 0;
  std::vector<size_t> source;  // per kept element, its index before
};

// Marks what `refs` use of `array`, renumbers them and drops the rest.
Result<Kept> keepReferenced(Json& doc, const char* array, const char* what, const std::vector<Slot>& refs) {
  const size_t n = arraySize(doc, array);
  std::vector<char> used(n, 0);
  for (const auto& r : refs) {
    const uint64_t i = r.value->get<uint64_t>();
    if (i >= n) return Error{r.where + ": " + what + " " + std::to_string(i) + " does not exist (the file has " + std::to_string(n) + ")"};
    used[i] = 1;
  }
  std::vector<size_t> renumbered(n, 0);
  Kept out;
  Json kept = Json::array();
  for (size_t i = 0; i < n; ++i)
    if (used[i]) {
      renumbered[i] = kept.size();
      out.source.push_back(i);
      kept.push_back(std::move(doc[array][i]));
    }
  for (const auto& r : refs) *r.value = renumbered[r.value->get<uint64_t>()];
  out.dropped = n - kept.size();
  if (n) doc[array] = std::move(kept);
  return out;
}

// Copies the ranges of one movable buffer that something still uses into fresh bytes. Ranges
// that overlap or touch move together; each keeps its offset modulo 4.
Status repack(const Bytes& from, std::vector<Range*>& ranges, const std::string& bufferWhere, Bytes& to) {
  struct Span {
    uint64_t start, end;
    Range* range;
  };
  std::vector<Span> spans;
  for (Range* r : ranges) {
    Json& o = *r->object;
    const Json* len = member(o, "byteLength");
    const Json* off = member(o, "byteOffset");
    if (!len || !isIndex(*len) || (off && !isIndex(*off))) return Error{r->where + ": byteOffset or byteLength is not a byte count"};
    const uint64_t start = off ? off->get<uint64_t>() : 0, end = start + len->get<uint64_t>();
    if (end > from.size() || end < start)
      return Error{r->where + ": bytes " + std::to_string(start) + " to " + std::to_string(end) + " lie past the end of " +
                   bufferWhere + " (" + std::to_string(from.size()) + " bytes)"};
    spans.push_back({start, end, r});
  }
  std::sort(spans.begin(), spans.end(), [](const Span& a, const Span& b) { return a.start < b.start; });
  to.clear();
  for (size_t i = 0; i < spans.size();) {
    uint64_t start = spans[i].start, end = spans[i].end;
    size_t j = i + 1;
    while (j < spans.size() && spans[j].start <= end) end = std::max(end, spans[j++].end);
    while (to.size() % 4 != start % 4) to.push_back(0);
    const uint64_t at = to.size();
    to.insert(to.end(), from.begin() + static_cast<std::ptrdiff_t>(start), from.begin() + static_cast<std::ptrdiff_t>(end));
    for (size_t k = i; k < j; ++k) (*spans[k].range->object)["byteOffset"] = at + (spans[k].start - start);
    i = j;
  }
  while (to.size() % 4) to.push_back(0);
  return Ok{};
}

}  // namespace

Result<CompactReport> compactDocument(Json& original, std::vector<CompactBuffer>& buffers) {
  CompactReport report;
  for (const auto& b : buffers)
    if (b.movable) report.bytesBefore += b.bytes.size();
  report.bytesAfter = report.bytesBefore;
  if (arraySize(original, "buffers") != buffers.size())
    return Error{"buffers: the document names " + std::to_string(arraySize(original, "buffers")) + " buffers, " +
                 std::to_string(buffers.size()) + " were given"};
  if (std::string ext = firstUnknownExtension(original); !ext.empty()) {
    report.keptAllBecause = "the file uses " + ext + ", which may name buffer data skinlab cannot see, so all of it was kept";
    return report;
  }
  // Worked on a copy, so that an error leaves the caller's document as it was.
  Json doc = original;
  auto accessors = keepReferenced(doc, "accessors", "accessor", accessorSlots(doc));
  if (!accessors) return accessors.error();
  auto views = keepReferenced(doc, "bufferViews", "bufferView", viewSlots(doc));
  if (!views) return views.error();
  trimViews(doc, buffers);
  std::vector<Range> ranges = bufferRanges(doc, views->source);
  std::vector<Slot> bufferRefs;
  for (auto& r : ranges) {
    Json* b = member(*r.object, "buffer");
    if (!b || !isIndex(*b)) return Error{r.where + ": it names no buffer"};
    bufferRefs.push_back({b, r.where + ".buffer"});
  }
  // The old buffer index of each range, before keepReferenced renumbers it.
  std::vector<uint64_t> oldBuffer;
  for (const auto& s : bufferRefs) oldBuffer.push_back(s.value->get<uint64_t>());
  auto dropped = keepReferenced(doc, "buffers", "buffer", bufferRefs);
  if (!dropped) return dropped.error();

  std::vector<CompactBuffer> out;
  for (size_t b = 0; b < buffers.size(); ++b) {
    std::vector<Range*> mine;
    for (size_t r = 0; r < ranges.size(); ++r)
      if (oldBuffer[r] == b) mine.push_back(&ranges[r]);
    if (mine.empty()) continue;  // dropped
    CompactBuffer kept;
    kept.movable = buffers[b].movable;
    if (kept.movable) {
      if (Status st = repack(buffers[b].bytes, mine, "buffers[" + std::to_string(b) + "]", kept.bytes); !st) return st.error();
      doc["buffers"][out.size()]["byteLength"] = kept.bytes.size();
    }
    out.push_back(std::move(kept));
  }
  // Empty arrays are not valid glTF (minItems 1).
  for (const char* array : {"accessors", "bufferViews", "buffers"})
    if (doc.contains(array) && doc[array].is_array() && doc[array].empty()) doc.erase(array);

  report.accessorsDropped = accessors->dropped;
  report.viewsDropped = views->dropped;
  report.buffersDropped = dropped->dropped;
  report.bytesAfter = 0;
  for (const auto& b : out)
    if (b.movable) report.bytesAfter += b.bytes.size();
  original = std::move(doc);
  buffers = std::move(out);
  return report;
}

}  // namespace skin

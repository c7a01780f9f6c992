#include "core/gltf/accessor_reader.h"

#include <cstring>
#include <tiny_gltf.h>

namespace skin::gltf {

namespace {
constexpr uint64_t kMaxComponents = 1ull << 26;  // 256 MiB of floats: no real mesh comes close

std::string where(int index) { return "accessors[" + std::to_string(index) + "]"; }

uint64_t strideOf(const tinygltf::BufferView& v, uint64_t elem) { return v.byteStride ? v.byteStride : elem; }

// Checks [offset, offset+length) inside a region of `capacity` bytes, overflow-safe.
bool fits(uint64_t offset, uint64_t length, uint64_t capacity) {
  return offset <= capacity && length <= capacity - offset;
}

std::string checkView(const tinygltf::Model& m, int view, const std::string& who) {
  if (view < 0 || view >= static_cast<int>(m.bufferViews.size()))
    return who + ": bufferView " + std::to_string(view) + " does not exist (the file has " +
           std::to_string(m.bufferViews.size()) + ")";
  const auto& bv = m.bufferViews[view];
  if (bv.buffer < 0 || bv.buffer >= static_cast<int>(m.buffers.size()))
    return "bufferViews[" + std::to_string(view) + "]: buffer " + std::to_string(bv.buffer) + " does not exist";
  uint64_t cap = m.buffers[bv.buffer].data.size();
  if (!fits(bv.byteOffset, bv.byteLength, cap))
    return "bufferViews[" + std::to_string(view) + "]: bytes " + std::to_string(bv.byteOffset) + ".." +
           std::to_string(uint64_t(bv.byteOffset) + bv.byteLength) + " run past the end of buffers[" +
           std::to_string(bv.buffer) + "] (" + std::to_string(cap) + " bytes)";
  return {};
}

double readComponent(const unsigned char* p, int ct, bool normalized) {
  switch (ct) {
    case TINYGLTF_COMPONENT_TYPE_FLOAT: { float f; std::memcpy(&f, p, 4); return f; }
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: return normalized ? p[0] / 255.0 : p[0];
    case TINYGLTF_COMPONENT_TYPE_BYTE: {
      int8_t v; std::memcpy(&v, p, 1);
      return normalized ? std::max(v / 127.0, -1.0) : v;
    }
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: {
      uint16_t v; std::memcpy(&v, p, 2);
      return normalized ? v / 65535.0 : v;
    }
    case TINYGLTF_COMPONENT_TYPE_SHORT: {
      int16_t v; std::memcpy(&v, p, 2);
      return normalized ? std::max(v / 32767.0, -1.0) : v;
    }
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT: { uint32_t v; std::memcpy(&v, p, 4); return v; }
    case TINYGLTF_COMPONENT_TYPE_INT: { int32_t v; std::memcpy(&v, p, 4); return v; }
    default: return 0;
  }
}

// Calls fn(elementIndex, componentIndex, pointer) over dense data then sparse overrides.
template <class Fn>
std::string visit(const tinygltf::Model& m, int index, Fn&& fn) {
  if (auto e = checkAccessor(m, index); !e.empty()) return e;
  const auto& a = m.accessors[index];
  const int comps = componentsOf(a.type);
  const int cb = componentBytes(a.componentType);
  const bool isMatrix = a.type == TINYGLTF_TYPE_MAT2 || a.type == TINYGLTF_TYPE_MAT3 || a.type == TINYGLTF_TYPE_MAT4;
  const int rows = a.type == TINYGLTF_TYPE_MAT2 ? 2 : a.type == TINYGLTF_TYPE_MAT3 ? 3 : 4;
  const uint64_t colBytes = isMatrix ? ((uint64_t(rows) * cb + 3) & ~uint64_t(3)) : 0;
  auto compOffset = [&](int c) -> uint64_t {
    if (!isMatrix) return uint64_t(c) * cb;
    return (c / rows) * colBytes + (c % rows) * cb;
  };
  if (a.bufferView >= 0) {
    const auto& bv = m.bufferViews[a.bufferView];
    const unsigned char* base = m.buffers[bv.buffer].data.data() + bv.byteOffset + a.byteOffset;
    uint64_t stride = strideOf(bv, elementBytes(a.type, a.componentType));
    for (size_t i = 0; i < a.count; ++i)
      for (int c = 0; c < comps; ++c) fn(i, c, base + i * stride + compOffset(c), a.componentType);
  }
  if (a.sparse.isSparse) {
    const auto& s = a.sparse;
    const auto& ibv = m.bufferViews[s.indices.bufferView];
    const auto& vbv = m.bufferViews[s.values.bufferView];
    const unsigned char* ib = m.buffers[ibv.buffer].data.data() + ibv.byteOffset + s.indices.byteOffset;
    const unsigned char* vb = m.buffers[vbv.buffer].data.data() + vbv.byteOffset + s.values.byteOffset;
    const int ibytes = componentBytes(s.indices.componentType);
    const uint64_t eb = elementBytes(a.type, a.componentType);
    for (int k = 0; k < s.count; ++k) {
      uint64_t target = static_cast<uint64_t>(readComponent(ib + uint64_t(k) * ibytes, s.indices.componentType, false));
      for (int c = 0; c < comps; ++c) fn(target, c, vb + k * eb + compOffset(c), a.componentType);
    }
  }
  return {};
}
}  // namespace

int componentsOf(int t) {
  switch (t) {
    case TINYGLTF_TYPE_SCALAR: return 1;
    case TINYGLTF_TYPE_VEC2: return 2;
    case TINYGLTF_TYPE_VEC3: return 3;
    case TINYGLTF_TYPE_VEC4: return 4;
    case TINYGLTF_TYPE_MAT2: return 4;
    case TINYGLTF_TYPE_MAT3: return 9;
    case TINYGLTF_TYPE_MAT4: return 16;
    default: return 0;
  }
}

int componentBytes(int ct) {
  switch (ct) {
    case TINYGLTF_COMPONENT_TYPE_BYTE:
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: return 1;
    case TINYGLTF_COMPONENT_TYPE_SHORT:
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: return 2;
    case TINYGLTF_COMPONENT_TYPE_INT:
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT:
    case TINYGLTF_COMPONENT_TYPE_FLOAT: return 4;
    default: return 0;  // DOUBLE is not a glTF 2.0 component type
  }
}

const char* typeName(int t) {
  switch (t) {
    case TINYGLTF_TYPE_SCALAR: return "SCALAR";
    case TINYGLTF_TYPE_VEC2: return "VEC2";
    case TINYGLTF_TYPE_VEC3: return "VEC3";
    case TINYGLTF_TYPE_VEC4: return "VEC4";
    case TINYGLTF_TYPE_MAT2: return "MAT2";
    case TINYGLTF_TYPE_MAT3: return "MAT3";
    case TINYGLTF_TYPE_MAT4: return "MAT4";
    default: return "unknown type";
  }
}

const char* componentTypeName(int ct) {
  switch (ct) {
    case TINYGLTF_COMPONENT_TYPE_BYTE: return "BYTE";
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: return "UNSIGNED_BYTE";
    case TINYGLTF_COMPONENT_TYPE_SHORT: return "SHORT";
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: return "UNSIGNED_SHORT";
    case TINYGLTF_COMPONENT_TYPE_INT: return "INT (not allowed in glTF 2.0)";
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT: return "UNSIGNED_INT";
    case TINYGLTF_COMPONENT_TYPE_FLOAT: return "FLOAT";
    default: return "unknown component type";
  }
}

uint64_t elementBytes(int t, int ct) {
  uint64_t cb = componentBytes(ct);
  switch (t) {
    case TINYGLTF_TYPE_MAT2: return 2 * ((2 * cb + 3) & ~uint64_t(3));
    case TINYGLTF_TYPE_MAT3: return 3 * ((3 * cb + 3) & ~uint64_t(3));
    case TINYGLTF_TYPE_MAT4: return 16 * cb;
    default: return componentsOf(t) * cb;
  }
}

uint64_t lastElementBytes(int t, int ct) {
  uint64_t cb = componentBytes(ct);
  switch (t) {
    case TINYGLTF_TYPE_MAT2: return ((2 * cb + 3) & ~uint64_t(3)) + 2 * cb;
    case TINYGLTF_TYPE_MAT3: return 2 * ((3 * cb + 3) & ~uint64_t(3)) + 3 * cb;
    default: return elementBytes(t, ct);
  }
}

std::string checkAccessor(const tinygltf::Model& m, int index) {
  if (index < 0 || index >= static_cast<int>(m.accessors.size()))
    return "accessor " + std::to_string(index) + " does not exist (the file has " + std::to_string(m.accessors.size()) +
           ")";
  const auto& a = m.accessors[index];
  const std::string w = where(index);
  const int comps = componentsOf(a.type);
  const int cb = componentBytes(a.componentType);
  if (!comps) return w + ": unknown type";
  if (!cb) return w + ": componentType " + std::to_string(a.componentType) + " is not a glTF 2.0 component type";
  if (a.count == 0) return w + ": count is 0 (at least 1 element required)";
  if (a.count > kMaxComponents / comps) return w + ": count " + std::to_string(a.count) + " is implausibly large";
  const uint64_t eb = elementBytes(a.type, a.componentType);
  if (a.bufferView >= 0) {
    if (auto e = checkView(m, a.bufferView, w); !e.empty()) return e;
    const auto& bv = m.bufferViews[a.bufferView];
    uint64_t stride = strideOf(bv, eb);
    if (stride < eb)
      return w + ": bufferViews[" + std::to_string(a.bufferView) + "].byteStride " + std::to_string(bv.byteStride) +
             " is smaller than one " + typeName(a.type) + " element (" + std::to_string(eb) + " bytes)";
    // The last element needs no padding after its last column (the validator agrees).
    uint64_t need = (uint64_t(a.count) - 1) * stride + lastElementBytes(a.type, a.componentType);
    if (!fits(a.byteOffset, need, bv.byteLength))
      return w + ": " + std::to_string(a.count) + " elements at byteOffset " + std::to_string(a.byteOffset) +
             " need " + std::to_string(uint64_t(a.byteOffset) + need) + " bytes, bufferViews[" +
             std::to_string(a.bufferView) + "] has " + std::to_string(bv.byteLength);
  } else if (a.byteOffset != 0) {
    return w + ": byteOffset " + std::to_string(a.byteOffset) + " without a bufferView";
  } else if (!a.sparse.isSparse) {
    // Allowed by the spec (all zeros), worth no error.
  }
  if (a.sparse.isSparse) {
    const auto& s = a.sparse;
    const std::string sw = w + ".sparse";
    if (s.count < 1 || uint64_t(s.count) > a.count)
      return sw + ": count " + std::to_string(s.count) + " must be between 1 and the accessor's count " +
             std::to_string(a.count);
    int ib = componentBytes(s.indices.componentType);
    if (s.indices.componentType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE &&
        s.indices.componentType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT &&
        s.indices.componentType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT)
      return sw + ".indices: componentType must be UNSIGNED_BYTE, UNSIGNED_SHORT or UNSIGNED_INT";
    if (auto e = checkView(m, s.indices.bufferView, sw + ".indices"); !e.empty()) return e;
    if (auto e = checkView(m, s.values.bufferView, sw + ".values"); !e.empty()) return e;
    if (s.indices.byteOffset < 0 || s.values.byteOffset < 0) return sw + ": negative byteOffset";
    const auto& ibv = m.bufferViews[s.indices.bufferView];
    const auto& vbv = m.bufferViews[s.values.bufferView];
    if (!fits(uint64_t(s.indices.byteOffset), uint64_t(s.count) * ib, ibv.byteLength))
      return sw + ".indices: " + std::to_string(s.count) + " indices run past bufferViews[" +
             std::to_string(s.indices.bufferView) + "]";
    if (!fits(uint64_t(s.values.byteOffset), uint64_t(s.count) * eb, vbv.byteLength))
      return sw + ".values: " + std::to_string(s.count) + " elements run past bufferViews[" +
             std::to_string(s.values.bufferView) + "]";
    const unsigned char* p = m.buffers[ibv.buffer].data.data() + ibv.byteOffset + s.indices.byteOffset;
    for (int k = 0; k < s.count; ++k) {
      uint64_t v = static_cast<uint64_t>(readComponent(p + uint64_t(k) * ib, s.indices.componentType, false));
      if (v >= a.count)
        return sw + ".indices[" + std::to_string(k) + "]: " + std::to_string(v) + " is not below the accessor's count " +
               std::to_string(a.count);
    }
  }
  return {};
}

std::string readFloats(const tinygltf::Model& m, int index, std::vector<float>& out) {
  if (auto e = checkAccessor(m, index); !e.empty()) return e;
  const auto& a = m.accessors[index];
  const int comps = componentsOf(a.type);
  out.assign(a.count * comps, 0.0f);
  const bool norm = a.normalized;
  return visit(m, index, [&](size_t i, int c, const unsigned char* p, int ct) {
    out[i * comps + c] = static_cast<float>(readComponent(p, ct, norm));
  });
}

std::string readUints(const tinygltf::Model& m, int index, std::vector<uint32_t>& out) {
  if (auto e = checkAccessor(m, index); !e.empty()) return e;
  const auto& a = m.accessors[index];
  if (a.componentType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE &&
      a.componentType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT &&
      a.componentType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT)
    return where(index) + ": componentType " + componentTypeName(a.componentType) +
           " where an unsigned integer type is required";
  const int comps = componentsOf(a.type);
  out.assign(a.count * comps, 0u);
  return visit(m, index, [&](size_t i, int c, const unsigned char* p, int ct) {
    out[i * comps + c] = static_cast<uint32_t>(readComponent(p, ct, false));
  });
}

}  // namespace skin::gltf

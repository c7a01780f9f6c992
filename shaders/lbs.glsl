// Linear blend skinning; mirrors src/core/skinning/reference.cpp lbsVertex().
Skinned lbs(SkinInput v) {
  mat4 m = mat4(0.0);
  for (int k = 0; k < 4; ++k) {
    if (v.weights0[k] != 0.0) m += v.weights0[k] * jointMatrix(v.joints0[k]);
    if (v.weights1[k] != 0.0) m += v.weights1[k] * jointMatrix(v.joints1[k]);
  }
  Skinned s;
  s.position = (m * vec4(v.position, 1.0)).xyz;
  s.normal = safeNormalize(mat3(m) * v.normal);
  return s;
}

#version 450
#extension GL_GOOGLE_include_directive : require
// The one vertex shader. The build compiles it once per interface (shaders/CMakeLists.txt), so
// that each method passes on only what its fragment stage reads: lavapipe stores and sets up
// every declared varying of every triangle, used or not.
//   FACET_IO_METHOD     0 flat, 1 Gouraud, 2 Phong (the METHOD constant picks the same code)
//   FACET_IO_TWO_SIDED  flat and Gouraud: the back colour is an output
//   FACET_PACKED_SLOTS  Phong: the flat outputs carrying the fragment stage's data (0: none)
//   FACET_PULL          flat on GPUs: the triangle is pulled from storage buffers (no attributes)
//   FACET_SURFACE       textured surfaces (surface.glsl): the surface attributes come in at
//                       locations 2-4 and the surface varyings go out
// Everything else reads the mesh through vertex attributes (location 0 position, 1 normal).

#include "lighting.glsl"
#if FACET_SURFACE
#include "surface.glsl"
#endif

#if FACET_PULL
struct Vertex {
  vec4 position;
  vec4 normal;
};
layout(std430, set = 1, binding = 0) readonly buffer VertexBuffer {
  Vertex vertices[];
};
layout(std430, set = 1, binding = 1) readonly buffer IndexBuffer {
  uint indices[];
};
#else
layout(location = 0) in vec4 inPosition;  // w = 1
layout(location = 1) in vec4 inNormal;    // w = 0
#endif

#if FACET_SURFACE
layout(location = 2) in vec4 inTexcoords;  // TEXCOORD_0 xy, TEXCOORD_1 zw
layout(location = 3) in vec4 inColor;      // COLOR_0 (1 where the mesh has none)
layout(location = 4) in vec4 inTangent;    // xyz, w the handedness (0 where the mesh has none)
layout(location = 4) out vec4 uvBaseMr;
layout(location = 5) out vec4 uvNormalOcclusion;
layout(location = 6) out vec2 uvEmissive;
layout(location = 7) out vec4 vertexColor;
layout(location = 9) flat out vec4 surfaceFactor[3];
#if FACET_IO_METHOD == 2
layout(location = 8) out vec4 eyeTangent;
#endif
#endif

#if FACET_IO_METHOD == 0 && FACET_PULL
layout(location = 0) flat out vec4 flatFront;
#if FACET_IO_TWO_SIDED
layout(location = 1) flat out vec4 flatBack;
#endif
#elif FACET_IO_METHOD == 0
layout(location = 0) out vec4 eyePosition;  // to flat.geom
#elif FACET_IO_METHOD == 1 && FACET_SURFACE
layout(location = 0) out vec4 splitDFront;
layout(location = 1) out vec3 splitSFront;
#if FACET_IO_TWO_SIDED
layout(location = 2) out vec4 splitDBack;
layout(location = 3) out vec3 splitSBack;
#endif
#elif FACET_IO_METHOD == 1
layout(location = 0) out vec4 colorFront;
#if FACET_IO_TWO_SIDED
layout(location = 1) out vec4 colorBack;
#endif
#else
layout(location = 0) out vec3 eyePosition;
layout(location = 1) out vec3 eyeNormal;
#if FACET_PACKED_SLOTS > 0
layout(location = FACET_PACKED_LOCATION) flat out vec4 packedOut[FACET_PACKED_SLOTS];
#endif
#endif

void main() {
#if FACET_SURFACE
  uvBaseMr = vec4(surfaceUv(0u, inTexcoords), surfaceUv(1u, inTexcoords));
  uvNormalOcclusion = vec4(surfaceUv(2u, inTexcoords), surfaceUv(3u, inTexcoords));
  uvEmissive = surfaceUv(4u, inTexcoords);
  vertexColor = inColor;
  for (uint k = 0u; k < 3u; ++k) surfaceFactor[k] = object.surface[k];
#if FACET_IO_METHOD == 2
  eyeTangent = vec4(mat3(object.modelView) * inTangent.xyz, inTangent.w);
#endif
#endif
#if FACET_IO_METHOD == 0 && FACET_PULL
  uint corner = uint(gl_VertexIndex);
  uint first = corner - corner % 3u;
  vec3 p0 = (object.modelView * vertices[indices[first]].position).xyz;
  vec3 p1 = (object.modelView * vertices[indices[first + 1u]].position).xyz;
  vec3 p2 = (object.modelView * vertices[indices[first + 2u]].position).xyz;
  // The geometric normal, scaled to |n| = sin(corner angle) so that the zero-length test in
  // shade() means "degenerate triangle", whatever the triangle's size.
  vec3 e1 = p1 - p0;
  vec3 e2 = p2 - p0;
  float scale = length(e1) * length(e2);
  vec3 n = scale > 0.0 ? cross(e1, e2) / scale : vec3(0.0);
  vec3 center = (p0 + p1 + p2) / 3.0;
  flatFront = shade(center, n, false);
#if FACET_IO_TWO_SIDED
  flatBack = shade(center, -n, true);
#endif
  vec3 p = corner == first ? p0 : (corner == first + 1u ? p1 : p2);
  gl_Position = frame.projection * vec4(p, 1.0);
#elif FACET_IO_METHOD == 0
  eyePosition = object.modelView * inPosition;
  gl_Position = frame.projection * eyePosition;
#else
  vec3 p = (object.modelView * inPosition).xyz;
  vec3 n = mat3(object.normalMatrix) * inNormal.xyz;
#if FACET_IO_METHOD == 1 && FACET_SURFACE
  shadeSplit(p, n, false, splitDFront, splitSFront);
#if FACET_IO_TWO_SIDED
  shadeSplit(p, -n, true, splitDBack, splitSBack);
#endif
#elif FACET_IO_METHOD == 1
  colorFront = gouraudVertexColor(p, n, false);
#if FACET_IO_TWO_SIDED
  colorBack = gouraudVertexColor(p, -n, true);
#endif
#else
  eyePosition = p;
  eyeNormal = n;
#if FACET_PACKED_SLOTS > 0
  for (uint s = 0u; s < packedSlotCount(); ++s) packedOut[s] = object.packed[s];
#endif
#endif
  gl_Position = frame.projection * vec4(p, 1.0);
#endif
}

#version 450
#extension GL_GOOGLE_include_directive : require
// The flat variant's geometry stage (FlatStrategy::GeometryStage, the automatic choice on CPU
// devices): it sees the whole triangle, so it computes the geometric normal and the centroid
// and shades once per triangle. On GPUs the vertex shader pulls the triangle instead
// (facet.vert with FACET_PULL); docs/BENCHMARKS.md has the measurements. Compiled once per
// FACET_IO_TWO_SIDED, matching the flat fragment interface, and with FACET_SURFACE for textured
// surfaces: then it shades the two parts D and S (surface.glsl) and passes the surface varyings
// on, so that the fragment stage applies the textures.

#include "lighting.glsl"
#ifndef FACET_SURFACE
#define FACET_SURFACE 0
#endif
#if FACET_SURFACE
#include "surface.glsl"
#endif

layout(triangles) in;
layout(triangle_strip, max_vertices = 3) out;

layout(location = 0) in vec4 eyePositionIn[];

#if FACET_SURFACE
layout(location = 4) in vec4 uvBaseMrIn[];
layout(location = 5) in vec4 uvNormalOcclusionIn[];
layout(location = 6) in vec2 uvEmissiveIn[];
layout(location = 7) in vec4 vertexColorIn[];
layout(location = 9) flat in vec4 surfaceFactorIn[][3];
layout(location = 0) flat out vec4 splitDFront;
layout(location = 1) flat out vec3 splitSFront;
#if FACET_IO_TWO_SIDED
layout(location = 2) flat out vec4 splitDBack;
layout(location = 3) flat out vec3 splitSBack;
#endif
layout(location = 4) out vec4 uvBaseMr;
layout(location = 5) out vec4 uvNormalOcclusion;
layout(location = 6) out vec2 uvEmissive;
layout(location = 7) out vec4 vertexColor;
layout(location = 9) flat out vec4 surfaceFactor[3];
#else
layout(location = 0) flat out vec4 flatFront;
#if FACET_IO_TWO_SIDED
layout(location = 1) flat out vec4 flatBack;
#endif
#endif

void main() {
  vec3 p0 = eyePositionIn[0].xyz;
  vec3 e1 = eyePositionIn[1].xyz - p0;
  vec3 e2 = eyePositionIn[2].xyz - p0;
  float scale = length(e1) * length(e2);
  vec3 n = scale > 0.0 ? cross(e1, e2) / scale : vec3(0.0);
  vec3 center = (p0 + eyePositionIn[1].xyz + eyePositionIn[2].xyz) / 3.0;
#if FACET_SURFACE
  vec4 dFront;
  vec3 sFront;
  shadeSplit(center, n, false, dFront, sFront);
#if FACET_IO_TWO_SIDED
  vec4 dBack;
  vec3 sBack;
  shadeSplit(center, -n, true, dBack, sBack);
#endif
  for (int i = 0; i < 3; ++i) {
    gl_Position = gl_in[i].gl_Position;
    splitDFront = dFront;
    splitSFront = sFront;
#if FACET_IO_TWO_SIDED
    splitDBack = dBack;
    splitSBack = sBack;
#endif
    uvBaseMr = uvBaseMrIn[i];
    uvNormalOcclusion = uvNormalOcclusionIn[i];
    uvEmissive = uvEmissiveIn[i];
    vertexColor = vertexColorIn[i];
    for (int k = 0; k < 3; ++k) surfaceFactor[k] = surfaceFactorIn[i][k];
    EmitVertex();
  }
  EndPrimitive();
#else
  vec4 front = shade(center, n, false);
#if FACET_IO_TWO_SIDED
  vec4 back = shade(center, -n, true);
#endif
  for (int i = 0; i < 3; ++i) {
    gl_Position = gl_in[i].gl_Position;
    flatFront = front;
#if FACET_IO_TWO_SIDED
    flatBack = back;
#endif
    EmitVertex();
  }
  EndPrimitive();
#endif
}

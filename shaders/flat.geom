#version 450
#extension GL_GOOGLE_include_directive : require
// The flat variant's geometry stage (FlatStrategy::GeometryStage, the automatic choice on CPU
// devices): it sees the whole triangle, so it computes the geometric normal and the centroid
// and shades once per triangle. On GPUs the vertex shader pulls the triangle instead
// (facet.vert with FACET_PULL); docs/BENCHMARKS.md has the measurements. Compiled once per
// FACET_IO_TWO_SIDED, matching the flat fragment interface.

#include "lighting.glsl"

layout(triangles) in;
layout(triangle_strip, max_vertices = 3) out;

layout(location = 0) in vec4 eyePositionIn[];

layout(location = 0) flat out vec4 flatFront;
#if FACET_IO_TWO_SIDED
layout(location = 1) flat out vec4 flatBack;
#endif

void main() {
  vec3 p0 = eyePositionIn[0].xyz;
  vec3 e1 = eyePositionIn[1].xyz - p0;
  vec3 e2 = eyePositionIn[2].xyz - p0;
  float scale = length(e1) * length(e2);
  vec3 n = scale > 0.0 ? cross(e1, e2) / scale : vec3(0.0);
  vec3 center = (p0 + eyePositionIn[1].xyz + eyePositionIn[2].xyz) / 3.0;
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
}

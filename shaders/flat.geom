#version 450
#extension GL_GOOGLE_include_directive : require
// The flat variant's geometry stage (FlatStrategy::GeometryStage, the automatic choice on CPU
// devices): it sees the whole triangle, so it computes the geometric normal and the centroid
// and shades once per triangle. On GPUs the vertex shader pulls the triangle instead
// (facet.vert); docs/BENCHMARKS.md has the measurements.

#include "lighting.glsl"

layout(triangles) in;
layout(triangle_strip, max_vertices = 3) out;

// The vertex shader's whole output interface (only the position is used here).
layout(location = 0) in vec4 eyePositionIn[];  // smooth0 of facet.vert
layout(location = 1) in vec4 smooth1In[];
layout(location = 2) flat in vec4 flatFrontIn[];
layout(location = 3) flat in vec4 flatBackIn[];

// The fragment shader's whole input interface, so that every input it declares is produced.
layout(location = 0) out vec4 smooth0;
layout(location = 1) out vec4 smooth1;
layout(location = 2) flat out vec4 flatFront;
layout(location = 3) flat out vec4 flatBack;

void main() {
  vec3 p0 = eyePositionIn[0].xyz;
  vec3 e1 = eyePositionIn[1].xyz - p0;
  vec3 e2 = eyePositionIn[2].xyz - p0;
  float scale = length(e1) * length(e2);
  vec3 n = scale > 0.0 ? cross(e1, e2) / scale : vec3(0.0);
  vec3 center = (p0 + eyePositionIn[1].xyz + eyePositionIn[2].xyz) / 3.0;
  vec4 front = shade(center, n, object.front);
  vec4 back = TWO_SIDED ? shade(center, -n, object.back) : front;
  for (int i = 0; i < 3; ++i) {
    gl_Position = gl_in[i].gl_Position;
    smooth0 = smooth1 = vec4(0.0);
    flatFront = front;
    flatBack = back;
    EmitVertex();
  }
  EndPrimitive();
}

#version 450
#extension GL_GOOGLE_include_directive : require
// The one vertex shader. Vertices are pulled from storage buffers: Gouraud and Phong draw
// indexed (gl_VertexIndex is the vertex), flat draws non-indexed (gl_VertexIndex is the corner,
// and the shader reads its whole triangle to get the geometric normal and the centroid).

#include "lighting.glsl"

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

layout(location = 0) out vec4 smooth0;  // Gouraud: front colour. Phong: eye-space position
layout(location = 1) out vec4 smooth1;  // Gouraud: back colour.  Phong: eye-space normal
layout(location = 2) flat out vec4 flatFront;  // flat
layout(location = 3) flat out vec4 flatBack;   // flat, two-sided

void main() {
    if (METHOD == METHOD_FLAT && FLAT_IN_GEOMETRY_STAGE) {
    smooth0 = object.modelView * vertices[gl_VertexIndex].position;  // to flat.geom
    gl_Position = frame.projection * smooth0;
  } else if (METHOD == METHOD_FLAT) {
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
    flatFront = shade(center, n, object.front);
    flatBack = TWO_SIDED ? shade(center, -n, object.back) : flatFront;
    vec3 p = corner == first ? p0 : (corner == first + 1u ? p1 : p2);
    gl_Position = frame.projection * vec4(p, 1.0);
  } else {
    Vertex v = vertices[gl_VertexIndex];
    vec3 p = (object.modelView * v.position).xyz;
    vec3 n = mat3(object.normalMatrix) * v.normal.xyz;
    if (METHOD == METHOD_GOURAUD) {
      smooth0 = shade(p, n, object.front);
      smooth1 = TWO_SIDED ? shade(p, -n, object.back) : smooth0;
    } else {
      smooth0 = vec4(p, 1.0);
      smooth1 = vec4(n, 0.0);
    }
    gl_Position = frame.projection * vec4(p, 1.0);
  }
}

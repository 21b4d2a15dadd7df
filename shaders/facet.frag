#version 450
#extension GL_GOOGLE_include_directive : require
// The one fragment shader, compiled once per interface like facet.vert: picks the flat or
// Gouraud colour by facing, or runs the equation per fragment for Phong. With
// FACET_PACKED_SLOTS > 0 (Phong's usual variant) it reads no uniform block at all.
#define FACET_FRAGMENT_STAGE 1

#include "lighting.glsl"

#if FACET_IO_METHOD == 0
layout(location = 0) flat in vec4 flatFront;
#if FACET_IO_TWO_SIDED
layout(location = 1) flat in vec4 flatBack;
#endif
#elif FACET_IO_METHOD == 1
layout(location = 0) in vec4 colorFront;
#if FACET_IO_TWO_SIDED
layout(location = 1) in vec4 colorBack;
#endif
#else
layout(location = 0) in vec3 eyePosition;
layout(location = 1) in vec3 eyeNormal;
#endif

layout(location = 0) out vec4 outColor;

void main() {
#if FACET_IO_METHOD == 0 && FACET_IO_TWO_SIDED
  outColor = gl_FrontFacing ? flatFront : flatBack;
#elif FACET_IO_METHOD == 0
  outColor = flatFront;
#elif FACET_IO_METHOD == 1 && FACET_IO_TWO_SIDED
  // Gouraud: the clamp to [0, 1] of the interpolated colour (SHADING_MODEL.md).
  outColor = clamp(gl_FrontFacing ? colorFront : colorBack, 0.0, 1.0);
#elif FACET_IO_METHOD == 1
  outColor = clamp(colorFront, 0.0, 1.0);
#else
  bool back = TWO_SIDED && !gl_FrontFacing;
  outColor = back ? shade(eyePosition, -eyeNormal, true) : shade(eyePosition, eyeNormal, false);
#endif
}

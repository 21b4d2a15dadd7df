#version 450
#extension GL_GOOGLE_include_directive : require
// The one fragment shader: picks the flat or Gouraud colour by facing, or runs the equation
// per fragment for Phong.

#include "lighting.glsl"

// Two smooth slots shared by the methods (lavapipe interpolates every declared input, so fewer
// is faster): Gouraud's front and back colours, or Phong's eye-space position and normal.
layout(location = 0) in vec4 smooth0;  // Gouraud: front colour. Phong: position (xyz)
layout(location = 1) in vec4 smooth1;  // Gouraud: back colour.  Phong: normal (xyz)
layout(location = 2) flat in vec4 flatFront;
layout(location = 3) flat in vec4 flatBack;

layout(location = 0) out vec4 outColor;

void main() {
  bool back = TWO_SIDED && !gl_FrontFacing;
  if (METHOD == METHOD_FLAT) {
    outColor = back ? flatBack : flatFront;
  } else if (METHOD == METHOD_GOURAUD) {
    outColor = back ? smooth1 : smooth0;
  } else {
    outColor = back ? shade(smooth0.xyz, -smooth1.xyz, object.back)
                    : shade(smooth0.xyz, smooth1.xyz, object.front);
  }
}

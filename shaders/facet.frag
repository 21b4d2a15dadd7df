#version 450
#extension GL_GOOGLE_include_directive : require
// The one fragment shader: picks the flat or Gouraud colour by facing, or runs the equation
// per fragment for Phong.

#include "lighting.glsl"

layout(location = 0) in vec4 smoothFront;
layout(location = 1) in vec4 smoothBack;
layout(location = 2) flat in vec4 flatFront;
layout(location = 3) flat in vec4 flatBack;
layout(location = 4) in vec3 eyePosition;
layout(location = 5) in vec3 eyeNormal;

layout(location = 0) out vec4 outColor;

void main() {
  bool back = TWO_SIDED && !gl_FrontFacing;
  if (METHOD == METHOD_FLAT) {
    outColor = back ? flatBack : flatFront;
  } else if (METHOD == METHOD_GOURAUD) {
    outColor = back ? smoothBack : smoothFront;
  } else {
    ObjectData object = objects[draw.objectIndex];
    outColor = back ? shade(eyePosition, -eyeNormal, object.back)
                    : shade(eyePosition, eyeNormal, object.front);
  }
}

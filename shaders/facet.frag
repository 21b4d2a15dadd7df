#version 450
#extension GL_GOOGLE_include_directive : require
// The one fragment shader, compiled once per interface like facet.vert: picks the flat or
// Gouraud colour by facing, or runs the equation per fragment for Phong. With
// FACET_PACKED_SLOTS > 0 (Phong's usual variant) it reads no uniform block at all.
#define FACET_FRAGMENT_STAGE 1

#include "lighting.glsl"
#if FACET_SURFACE
#include "surface.glsl"
#endif

#if FACET_SURFACE
layout(location = 4) in vec4 uvBaseMr;
layout(location = 5) in vec4 uvNormalOcclusion;
layout(location = 6) in vec2 uvEmissive;
layout(location = 7) in vec4 vertexColor;
layout(location = 9) flat in vec4 surfaceFactor[3];
#endif

#if FACET_SURFACE && FACET_IO_METHOD != 2
// Gouraud interpolates D and S; Flat's are constant over the triangle (flat.geom).
#if FACET_IO_METHOD == 0
#define FACET_SPLIT_QUALIFIER flat
#else
#define FACET_SPLIT_QUALIFIER
#endif
layout(location = 0) FACET_SPLIT_QUALIFIER in vec4 splitDFront;
layout(location = 1) FACET_SPLIT_QUALIFIER in vec3 splitSFront;
#if FACET_IO_TWO_SIDED
layout(location = 2) FACET_SPLIT_QUALIFIER in vec4 splitDBack;
layout(location = 3) FACET_SPLIT_QUALIFIER in vec3 splitSBack;
#endif
#elif FACET_IO_METHOD == 0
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
#if FACET_SURFACE
layout(location = 8) in vec4 eyeTangent;
#endif
#endif

layout(location = 0) out vec4 outColor;

void main() {
#if FACET_SURFACE
  // Every texture is sampled here, in uniform control flow, before anything may discard.
  vec4 baseTexel = surfaceHas(SURFACE_BASE_COLOR) ? texture(baseColorTexture, uvBaseMr.xy)
                                                  : vec4(1.0);
  vec3 emissiveTexel =
      surfaceHas(SURFACE_EMISSIVE) ? texture(emissiveTexture, uvEmissive).rgb : vec3(1.0);
  vec4 baseFactor = surfaceFactor[0];
  vec3 emission = surfaceFactor[1].rgb * emissiveTexel;
  float cutoff = surfaceFactor[1].a;
  float metallic = surfaceFactor[2].x;
#if FACET_IO_METHOD == 2
  vec4 mrTexel = surfaceHas(SURFACE_METALLIC_ROUGHNESS)
                     ? texture(metallicRoughnessTexture, uvBaseMr.zw)
                     : vec4(1.0);
  vec3 normalTexel = surfaceHas(SURFACE_NORMAL)
                         ? texture(normalTexture, uvNormalOcclusion.xy).rgb
                         : vec3(0.5, 0.5, 1.0);
  float occlusionTexel =
      surfaceHas(SURFACE_OCCLUSION) ? texture(occlusionTexture, uvNormalOcclusion.zw).r : 1.0;
  vec4 s = baseFactor * baseTexel * vertexColor;
  SurfacePoint m;
  metallic *= mrTexel.b;
  // docs/GLTF.md, "Materials": F0 = k_s, the diffuse keeps what the Fresnel term leaves.
  m.ks = mix(vec3(0.04), s.rgb, metallic);
  m.kd = s.rgb * (1.0 - metallic) * (vec3(1.0) - m.ks);
  m.ka = m.kd;
  m.occlusion = 1.0 + surfaceFactor[2].w * (occlusionTexel - 1.0);
  m.roughness = surfaceFactor[2].y * mrTexel.g;
  m.ke = emission;
  m.shininess = shininessFromRoughness(m.roughness);
  m.alpha = surfaceAlpha(s.a, cutoff);
  vec3 N = surfaceHas(SURFACE_NORMAL)
               ? perturbedNormal(eyeNormal, eyeTangent, normalTexel, surfaceFactor[2].z)
               : eyeNormal;
  bool back = TWO_SIDED && !gl_FrontFacing;
  vec4 c = back ? shadeSurface(eyePosition, -N, true, m) : shadeSurface(eyePosition, N, false, m);
  outColor = vec4(clamp(c.rgb, 0.0, 1.0), c.a);
#else
  vec4 c = baseTexel * vertexColor;
  float alpha = surfaceAlpha(baseFactor.a * c.a, cutoff);
#if FACET_IO_TWO_SIDED
  bool back = !gl_FrontFacing;
  vec3 D = back ? splitDBack.rgb : splitDFront.rgb;
  vec3 S = back ? splitSBack : splitSFront;
#else
  vec3 D = splitDFront.rgb;
  vec3 S = splitSFront;
#endif
  vec3 rgb = D * c.rgb + S * mix(vec3(1.0), c.rgb, metallic) + emission;
  outColor = vec4(clamp(rgb, 0.0, 1.0), alpha);
#endif
#elif FACET_IO_METHOD == 0 && FACET_IO_TWO_SIDED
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

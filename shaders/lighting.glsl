// The shading equation of SHADING_MODEL.md, shared by facet.vert (flat, Gouraud), flat.geom
// (flat) and facet.frag (Phong). Every undefined case of the algebra is handled explicitly:
// lavapipe's pow(0, 0) is 0 and normalize(vec3(0)) is NaN, so neither is relied on.
//
// How per-draw data reaches each stage (docs/ARCHITECTURE.md, "Per-draw data"):
// - The vertex and geometry stages read the frame and object uniform blocks.
// - The Phong fragment stage reads NO uniform block when its data fits in the packed flat
//   varyings (FACET_PACKED_SLOTS > 0, the usual case): on llvmpipe every uniform read in a
//   fragment shader is a bounds-checked 8-lane gather, where a flat input is one broadcast per
//   triangle. The CPU computes the products k_a I_a, k_d I_d, k_s I_s per light and the constant
//   term (emission + k_a global ambient + the ambient of lights that do not attenuate) once per
//   object and frame (renderer: packFragmentData), the vertex shader copies them to flat
//   outputs, and the fragment shader reads them through the accessors below. Do not put a
//   uniform read back into the fragment stage: bench.sh measures what it costs.
// - Scenes whose lights need more slots than the interface has fall back to reading the
//   uniform blocks in the fragment stage (FACET_PACKED_SLOTS == 0), with the same arithmetic.

const uint METHOD_FLAT = 0u;
const uint METHOD_GOURAUD = 1u;
const uint METHOD_PHONG = 2u;

const uint LIGHT_DIRECTIONAL = 0u;
const uint LIGHT_POINT = 1u;
const uint LIGHT_SPOT = 2u;

// The variant switches. One pipeline per combination a scene uses (engine/src/pipeline_key.hpp);
// their IDs are defined once, in spec_constants.h.
#include "spec_constants.h"
layout(constant_id = FACET_SC_METHOD) const uint METHOD = METHOD_PHONG;
layout(constant_id = FACET_SC_LIGHT_COUNT) const uint LIGHT_COUNT = 1u;
// Two bits per light (light i at bits 2i..2i+1): its kind, so that the loop over a scene's
// lights is unrolled with only the code each light needs.
layout(constant_id = FACET_SC_LIGHT_KINDS) const uint LIGHT_KINDS = 1u;
layout(constant_id = FACET_SC_TWO_SIDED) const bool TWO_SIDED = false;
// False when no material drawn by this pipeline has a specular term: the specular path is gone.
layout(constant_id = FACET_SC_SPECULAR) const bool SPECULAR = true;
// Flat only: the triangle is assembled by the geometry stage (flat.geom) instead of being pulled
// by the vertex shader: the faster way on lavapipe (docs/BENCHMARKS.md).
layout(constant_id = FACET_SC_FLAT_IN_GEOMETRY_STAGE) const bool FLAT_IN_GEOMETRY_STAGE = false;
// One bit per light: set when its attenuation is not (1, 0, 0), so that a plain light skips the
// distance and the division.
layout(constant_id = FACET_SC_LIGHT_ATTENUATED) const uint LIGHT_ATTENUATED = 0u;
// One bit per light: set when it falls off as glTF's KHR_lights_punctual says (range window,
// smooth cone between inner and outer angle) instead of the lecture's cutoff and exponent.
layout(constant_id = FACET_SC_LIGHT_GLTF_FALLOFF) const uint LIGHT_GLTF_FALLOFF = 0u;
// Gouraud only: clamp each vertex colour before interpolation (GouraudClamp::Vertex, the old
// fixed-function rule) instead of interpolating the unclamped colour (the lecture's way).
layout(constant_id = FACET_SC_GOURAUD_CLAMP_VERTEX) const bool GOURAUD_CLAMP_VERTEX = false;
// Textured surfaces (surface.glsl, modules built with FACET_SURFACE): which of the material's
// textures are sampled, and its alpha mode. 0 for every lecture material.
layout(constant_id = FACET_SC_SURFACE_FEATURES) const uint SURFACE_FEATURES = 0u;

const uint MAX_LIGHTS = 16u;
// The packed per-object array the CPU fills for the Phong fragment stage (gpu_layout.hpp).
const uint MAX_PACKED_SLOTS = 28u;
const float ZERO_LENGTH2 = 1e-12;  // |N|^2 and |L + V|^2 below this are treated as zero
const float LIGHT_AT_POINT = 1e-6;  // a point light closer than this gives its ambient term only
const float MIN_DENOMINATOR = 1e-30;
// The unclamped colour Gouraud interpolates is bounded to this, so that an extreme but valid
// attenuation (1 / a with a tiny a) stays finite through the interpolation; below it nothing
// changes. The CPU reference bounds it the same way.
const float MAX_UNCLAMPED = 65504.0;

#ifndef FACET_PACKED_SLOTS
#define FACET_PACKED_SLOTS 0
#endif
#ifndef FACET_SURFACE
#define FACET_SURFACE 0
#endif
// The first location of the packed flat inputs: after the surface's varyings in surface
// modules (surface.glsl lists them).
#if FACET_SURFACE
#define FACET_PACKED_LOCATION 12
#else
#define FACET_PACKED_LOCATION 2
#endif

struct MaterialData {
  vec4 ambient;
  vec4 diffuse;
  vec4 specular;
  vec4 emission;
  vec4 params;  // x: shininess
};

struct LightData {
  vec4 position;     // eye space; w = 0 directional
  vec4 ambient;
  vec4 diffuse;
  vec4 specular;
  vec4 attenuation;  // a, b, c
  vec4 spot;         // xyz: unit spot direction (eye space), w: cos(cutoff)
  vec4 spotParams;   // x: exponent; glTF falloff: y cos(inner angle), z range (0: none)
};

uint lightKind(uint i) { return (LIGHT_KINDS >> (2u * i)) & 3u; }
bool lightAttenuated(uint i) { return ((LIGHT_ATTENUATED >> i) & 1u) != 0u; }
bool lightGltfFalloff(uint i) { return ((LIGHT_GLTF_FALLOFF >> i) & 1u) != 0u; }
// A plain light has att = spot = 1 everywhere, so its ambient term is a constant of the draw.
bool lightPlain(uint i) {
  return lightKind(i) != LIGHT_SPOT && !lightAttenuated(i) && !lightGltfFalloff(i);
}

// The packed layout, mirrored by engine/src/fragment_packing.cpp (the tests compare images, so a
// drift shows as wrong pixels). Slot 0: the front constant term (rgb) and alpha; slot 1 the
// back's when two-sided. Then per light: its position (w: cos cutoff); for a spot its direction
// (w: exponent, or cos(inner) with glTF falloff); for attenuation or glTF falloff (a, b, c,
// range); then per side: k_d I_d (w: shininess), k_s I_s when SPECULAR, k_a I_a unless plain.
uint sideCount() { return TWO_SIDED ? 2u : 1u; }
uint lightGeometrySlots(uint i) {
  return 1u + (lightKind(i) == LIGHT_SPOT ? 1u : 0u) +
         ((lightAttenuated(i) || lightGltfFalloff(i)) ? 1u : 0u);
}
uint lightMaterialSlots(uint i) { return 1u + (SPECULAR ? 1u : 0u) + (lightPlain(i) ? 0u : 1u); }
uint lightBase(uint i) {
  uint base = sideCount();
  for (uint j = 0u; j < i; ++j) base += lightGeometrySlots(j) + sideCount() * lightMaterialSlots(j);
  return base;
}
uint packedSlotCount() { return lightBase(LIGHT_COUNT); }
uint materialSlot(uint i, uint side) {
  return lightBase(i) + lightGeometrySlots(i) + side * lightMaterialSlots(i);
}

#if FACET_PACKED_SLOTS > 0 && defined(FACET_FRAGMENT_STAGE)
// ---- Fragment stage, packed: every value comes from a flat input. ----
layout(location = FACET_PACKED_LOCATION) flat in vec4 packedIn[FACET_PACKED_SLOTS];

vec4 packedSlot(uint s) { return packedIn[s]; }
#else
// ---- Uniform blocks: vertex and geometry stages, and the fragment stage's fallback. ----
layout(std140, set = 0, binding = 0) uniform FrameData {
  mat4 projection;
  vec4 globalAmbient;
  LightData lights[MAX_LIGHTS];
} frame;

struct ObjectData {
  mat4 modelView;
  mat4 normalMatrix;  // inverse transpose of the upper 3x3 of modelView, in a mat4
  MaterialData front;
  MaterialData back;
  vec4 packed[MAX_PACKED_SLOTS];  // the Phong fragment stage's data (layout above)
  // Textured surfaces (surface.glsl): 0 baseColorFactor; 1 emissive rgb, alphaCutoff;
  // 2 metallic, roughness, normal scale, occlusion strength.
  vec4 surface[3];
  // Per texture k (base colour, metallic-roughness, normal, occlusion, emissive): rows 2k and
  // 2k + 1 of its KHR_texture_transform, (a, b, c) with u' = a u + b v + c; row 2k's w is the
  // TEXCOORD set it reads (0 or 1).
  vec4 uvTransform[10];
};

// The drawn object: a dynamic uniform buffer, one aligned slot per object, selected by the
// dynamic offset of each draw.
layout(std140, set = 0, binding = 1) uniform ObjectBlock {
  ObjectData object;
};

vec4 packedSlot(uint s) { return object.packed[s]; }
#endif

#if FACET_PACKED_SLOTS > 0 && defined(FACET_FRAGMENT_STAGE)
vec3 constantTerm(bool back) { return packedSlot(back ? 1u : 0u).rgb; }
float materialAlpha(bool back) { return packedSlot(back ? 1u : 0u).a; }
vec3 lightPosition(uint i) { return packedSlot(lightBase(i)).xyz; }
float lightCosCutoff(uint i) { return packedSlot(lightBase(i)).w; }
vec3 lightSpotDirection(uint i) { return packedSlot(lightBase(i) + 1u).xyz; }
float lightSpotExponent(uint i) { return packedSlot(lightBase(i) + 1u).w; }
float lightCosInner(uint i) { return packedSlot(lightBase(i) + 1u).w; }
uint falloffSlot(uint i) { return lightBase(i) + (lightKind(i) == LIGHT_SPOT ? 2u : 1u); }
vec3 lightAttenuation(uint i) { return packedSlot(falloffSlot(i)).xyz; }
float lightRange(uint i) { return packedSlot(falloffSlot(i)).w; }
float shininess(uint i, bool back) { return packedSlot(materialSlot(i, back ? 1u : 0u)).w; }
vec3 diffuseProduct(uint i, bool back) { return packedSlot(materialSlot(i, back ? 1u : 0u)).rgb; }
vec3 specularProduct(uint i, bool back) {
  return packedSlot(materialSlot(i, back ? 1u : 0u) + 1u).rgb;
}
vec3 ambientProduct(uint i, bool back) {
  return packedSlot(materialSlot(i, back ? 1u : 0u) + (SPECULAR ? 2u : 1u)).rgb;
}
#else
// Field by field: a whole block struct chosen by ?: makes glslang emit a mistyped copy.
vec4 materialAmbient(bool back) { return back ? object.back.ambient : object.front.ambient; }
vec4 materialDiffuse(bool back) { return back ? object.back.diffuse : object.front.diffuse; }
vec4 materialSpecular(bool back) { return back ? object.back.specular : object.front.specular; }
vec4 materialEmission(bool back) { return back ? object.back.emission : object.front.emission; }
// The same sums as the CPU's packing, in the same order, so both paths give the same colour.
vec3 constantTerm(bool back) {
  vec3 ka = materialAmbient(back).rgb;
  vec3 c = materialEmission(back).rgb + ka * frame.globalAmbient.rgb;
  for (uint i = 0u; i < LIGHT_COUNT; ++i)
    if (lightPlain(i)) c += ka * frame.lights[i].ambient.rgb;
  return c;
}
float materialAlpha(bool back) { return materialDiffuse(back).a; }
vec3 lightPosition(uint i) { return frame.lights[i].position.xyz; }
float lightCosCutoff(uint i) { return frame.lights[i].spot.w; }
vec3 lightSpotDirection(uint i) { return frame.lights[i].spot.xyz; }
float lightSpotExponent(uint i) { return frame.lights[i].spotParams.x; }
float lightCosInner(uint i) { return frame.lights[i].spotParams.y; }
vec3 lightAttenuation(uint i) { return frame.lights[i].attenuation.xyz; }
float lightRange(uint i) { return frame.lights[i].spotParams.z; }
float shininess(uint i, bool back) { return back ? object.back.params.x : object.front.params.x; }
vec3 diffuseProduct(uint i, bool back) {
  return materialDiffuse(back).rgb * frame.lights[i].diffuse.rgb;
}
vec3 specularProduct(uint i, bool back) {
  return materialSpecular(back).rgb * frame.lights[i].specular.rgb;
}
vec3 ambientProduct(uint i, bool back) {
  return materialAmbient(back).rgb * frame.lights[i].ambient.rgb;
}
#endif

// x^e with x^0 = 1 (also for x = 0), a non-positive base giving 0, and the base clamped to 1 so
// that a cosine rounded to 1 + 1 ulp cannot overflow under a large exponent. Written with
// selects, not branches: lavapipe runs 8 fragments in lock-step and a branch costs both paths.
float definedPow(float x, float e) {
  float p = pow(clamp(x, 1e-30, 1.0), e);
  return e == 0.0 ? 1.0 : (x > 0.0 ? p : 0.0);
}

// P: eye-space point. rawN: the normal, any length (zero allowed). back: shade with the back
// material. Returns rgb in [0, MAX_UNCLAMPED] (not clamped to 1), a = kd.a.
vec4 shadeUnclamped(vec3 P, vec3 rawN, bool back) {
  vec3 color = constantTerm(back);

  float n2 = dot(rawN, rawN);
  bool hasNormal = n2 >= ZERO_LENGTH2;
  vec3 N = rawN * inversesqrt(max(n2, ZERO_LENGTH2));
  float p2 = dot(P, P);
  vec3 V = p2 > 0.0 ? -P * inversesqrt(max(p2, 1e-30)) : vec3(0.0, 0.0, 1.0);

  for (uint i = 0u; i < LIGHT_COUNT; ++i) {
    uint kind = lightKind(i);
    vec3 L;
    float att = 1.0;
    float spot = 1.0;
    bool atPoint = false;
    if (kind == LIGHT_DIRECTIONAL) {
      L = lightPosition(i);  // unit: normalised on the CPU in double precision
    } else {
      vec3 toLight = lightPosition(i) - P;
      float d2 = dot(toLight, toLight);
      atPoint = d2 < LIGHT_AT_POINT * LIGHT_AT_POINT;
      float invD = inversesqrt(max(d2, 1e-30));
      L = toLight * invD;
      if (lightAttenuated(i)) {
        float d = d2 * invD;
        vec3 abc = lightAttenuation(i);
        att = 1.0 / max(abc.x + d * (abc.y + abc.z * d), MIN_DENOMINATOR);
      }
      if (lightGltfFalloff(i)) {
        float range = lightRange(i);
        float r = d2 * invD / max(range, 1e-30);
        att *= range > 0.0 ? clamp(1.0 - (r * r) * (r * r), 0.0, 1.0) : 1.0;
      }
      if (kind == LIGHT_SPOT) {
        float c = dot(-L, lightSpotDirection(i));
        if (lightGltfFalloff(i)) {
          float cosOuter = lightCosCutoff(i);
          float width = max(lightCosInner(i) - cosOuter, 0.001);
          float t = clamp((c - cosOuter) / width, 0.0, 1.0);
          spot = t * t;
        } else {
          spot = c >= lightCosCutoff(i) ? definedPow(c, lightSpotExponent(i)) : 0.0;
        }
      }
    }

    // A plain light's ambient term is in constantTerm, so it adds none here.
    vec3 ambient = lightPlain(i) ? vec3(0.0) : ambientProduct(i, back);
    float ln = dot(L, N);
    vec3 term = ambient + (hasNormal ? max(ln, 0.0) : 0.0) * diffuseProduct(i, back);
    if (SPECULAR) {
      vec3 h = L + V;
      float h2 = dot(h, h);
      float nh = dot(N, h * inversesqrt(max(h2, ZERO_LENGTH2)));
      float highlight = definedPow(nh, shininess(i, back));
      bool lit = hasNormal && ln > 0.0 && h2 >= ZERO_LENGTH2;
      term += (lit ? highlight : 0.0) * specularProduct(i, back);
    }
    // A light at the point (L undefined) gives its ambient term only, unattenuated.
    color += atPoint ? ambient : att * spot * term;
  }
  return vec4(clamp(color, 0.0, MAX_UNCLAMPED), materialAlpha(back));
}

// The equation with its final clamp: rgb in [0, 1], a = kd.a.
vec4 shade(vec3 P, vec3 rawN, bool back) {
  vec4 c = shadeUnclamped(P, rawN, back);
  return vec4(clamp(c.rgb, 0.0, 1.0), c.a);
}

// Gouraud's vertex colour: clamped here only with GOURAUD_CLAMP_VERTEX.
vec4 gouraudVertexColor(vec3 P, vec3 rawN, bool back) {
  return GOURAUD_CLAMP_VERTEX ? shade(P, rawN, back) : shadeUnclamped(P, rawN, back);
}

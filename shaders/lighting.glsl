// The shading equation of SHADING_MODEL.md, shared by facet.vert (flat, Gouraud) and
// facet.frag (Phong). Every undefined case of the algebra is handled explicitly: lavapipe's
// pow(0, 0) is 0 and normalize(vec3(0)) is NaN, so neither is relied on.

const uint METHOD_FLAT = 0u;
const uint METHOD_GOURAUD = 1u;
const uint METHOD_PHONG = 2u;

const uint LIGHT_DIRECTIONAL = 0u;
const uint LIGHT_POINT = 1u;
const uint LIGHT_SPOT = 2u;

// The variant switches. One pipeline per combination a scene uses (engine/src/pipeline_key.hpp).
layout(constant_id = 0) const uint METHOD = METHOD_PHONG;
layout(constant_id = 1) const uint LIGHT_COUNT = 1u;
// Two bits per light (light i at bits 2i..2i+1): its kind, so that the loop over a scene's
// lights is unrolled with only the code each light needs.
layout(constant_id = 2) const uint LIGHT_KINDS = 1u;
layout(constant_id = 3) const bool TWO_SIDED = false;
// False when no material drawn by this pipeline has a specular term: the specular path is gone.
layout(constant_id = 4) const bool SPECULAR = true;

const uint MAX_LIGHTS = 16u;
const float ZERO_LENGTH2 = 1e-12;  // |N|^2 and |L + V|^2 below this are treated as zero
const float LIGHT_AT_POINT = 1e-6;  // a point light closer than this gives its ambient term only
const float MIN_DENOMINATOR = 1e-30;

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
  vec4 spotParams;   // x: exponent
};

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
};

layout(std430, set = 0, binding = 1) readonly buffer ObjectBuffer {
  ObjectData objects[];
};

layout(push_constant) uniform DrawData {
  uint objectIndex;
} draw;

// x^e with x^0 = 1 (also for x = 0) and a non-positive base giving 0.
float definedPow(float x, float e) {
  if (e == 0.0) return 1.0;
  if (x <= 0.0) return 0.0;
  return pow(x, e);
}

uint lightKind(uint i) { return (LIGHT_KINDS >> (2u * i)) & 3u; }

// P: eye-space point. rawN: the normal, any length (zero allowed). Returns rgb clamped, a = kd.a.
vec4 shade(vec3 P, vec3 rawN, MaterialData m) {
  vec3 color = m.emission.rgb + m.ambient.rgb * frame.globalAmbient.rgb;

  float n2 = dot(rawN, rawN);
  bool hasNormal = n2 >= ZERO_LENGTH2;
  vec3 N = hasNormal ? rawN * inversesqrt(n2) : vec3(0.0);
  float p2 = dot(P, P);
  vec3 V = p2 > 0.0 ? -P * inversesqrt(p2) : vec3(0.0, 0.0, 1.0);

  for (uint i = 0u; i < LIGHT_COUNT; ++i) {
    uint kind = lightKind(i);
    vec4 lightPos = frame.lights[i].position;
    vec3 L;
    float att = 1.0;
    float spot = 1.0;
    bool atPoint = false;
    if (kind == LIGHT_DIRECTIONAL) {
      L = normalize(lightPos.xyz);  // non-zero: checked when the scene is loaded
    } else {
      vec3 toLight = lightPos.xyz - P;
      float d = length(toLight);
      atPoint = d < LIGHT_AT_POINT;
      vec3 abc = frame.lights[i].attenuation.xyz;
      att = 1.0 / max(abc.x + abc.y * d + abc.z * d * d, MIN_DENOMINATOR);
      L = atPoint ? vec3(0.0) : toLight / d;
      if (kind == LIGHT_SPOT && !atPoint) {
        float c = dot(-L, frame.lights[i].spot.xyz);
        spot = c >= frame.lights[i].spot.w ? definedPow(max(c, 0.0), frame.lights[i].spotParams.x)
                                           : 0.0;
      }
    }

    vec3 ambient = m.ambient.rgb * frame.lights[i].ambient.rgb;
    if (atPoint) {
      // L is undefined: the light gives its ambient term only, unattenuated.
      color += ambient;
      continue;
    }
    vec3 term = ambient;
    if (hasNormal) {
      float ln = dot(L, N);
      term += max(ln, 0.0) * m.diffuse.rgb * frame.lights[i].diffuse.rgb;
      if (SPECULAR && ln > 0.0) {
        vec3 h = L + V;
        float h2 = dot(h, h);
        if (h2 >= ZERO_LENGTH2) {
          float nh = max(dot(N, h * inversesqrt(h2)), 0.0);
          term += definedPow(nh, m.params.x) * m.specular.rgb * frame.lights[i].specular.rgb;
        }
      }
    }
    color += att * spot * term;
  }
  return vec4(clamp(color, 0.0, 1.0), m.diffuse.a);
}

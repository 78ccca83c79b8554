#version 450 core
// Screen-space ambient occlusion (Alchemy-style obscurance): samples on a per-pixel rotated spiral
// within a world-space radius around the pixel's view-space position. Deterministic.
uniform sampler2D u_normal_id;
uniform sampler2D u_depth;
uniform vec2 u_near_far;
uniform vec2 u_tan_half_fov;  // (tan x, tan y)
uniform int u_samples;         // <= 32
// Per sample i: (cos, sin) of its angle on the spiral, (i + 0.5) / u_samples. The pixel's rotation is
// applied to these, so a pixel takes two trigonometric functions instead of two per sample.
uniform vec3 u_spiral[32];
uniform float u_radius;       // world units
uniform float u_intensity;

layout(location = 0) out vec4 o_ao;

float linear_depth(float d) {
  float n = u_near_far.x, f = u_near_far.y;
  return 2.0 * n * f / (f + n - (d * 2.0 - 1.0) * (f - n));
}

vec3 view_position(ivec2 p, vec2 size, float z) {
  vec2 ndc = (vec2(p) + 0.5) / size * 2.0 - 1.0;
  return vec3(ndc * u_tan_half_fov * z, -z);
}

void main() {
  ivec2 p = ivec2(gl_FragCoord.xy);
  float d0 = texelFetch(u_depth, p, 0).r;
  if (d0 >= 1.0 || u_samples <= 0) {
    o_ao = vec4(1.0);
    return;
  }
  vec2 size = vec2(textureSize(u_depth, 0));
  float z0 = linear_depth(d0);
  vec3 P = view_position(p, size, z0);
  vec3 n = texelFetch(u_normal_id, p, 0).xyz * 2.0 - 1.0;
  float radius_px = u_radius * size.y / (2.0 * u_tan_half_fov.y * z0);
  float rot = 6.2831853 * fract(52.9829189 * fract(0.06711056 * float(p.x) + 0.00583715 * float(p.y)));
  mat2 turn = mat2(cos(rot), sin(rot), -sin(rot), cos(rot));
  float sum = 0.0;
  for (int i = 0; i < u_samples; ++i) {
    float a = u_spiral[i].z;
    vec2 off = turn * u_spiral[i].xy * max(a * radius_px, 1.0);
    ivec2 q = clamp(p + ivec2(off), ivec2(0), ivec2(size) - 1);
    float d = texelFetch(u_depth, q, 0).r;
    if (d >= 1.0) continue;
    vec3 v = view_position(q, size, linear_depth(d)) - P;
    float vv = dot(v, v);
    if (vv > u_radius * u_radius) continue;
    sum += max(0.0, dot(v, n) - 0.002 * z0) / (vv + 0.01 * u_radius * u_radius);
  }
  float ao = max(0.0, 1.0 - u_intensity * 2.0 * sum * u_radius * 0.5 / float(u_samples));
  o_ao = vec4(ao);
}

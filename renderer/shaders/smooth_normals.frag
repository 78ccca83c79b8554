#version 450 core
// Trilateral (edge-preserving) filter on the normal buffer: spatial Gaussian x depth similarity x
// normal similarity, and never across two different chains.
uniform sampler2D u_normal_id;
uniform sampler2D u_depth;
uniform int u_radius;        // half-width in pixels
uniform vec2 u_near_far;
uniform float u_sigma_depth; // world units

layout(location = 0) out vec4 o_normal_id;

float linear_depth(float d) {
  float n = u_near_far.x, f = u_near_far.y;
  return 2.0 * n * f / (f + n - (d * 2.0 - 1.0) * (f - n));
}

void main() {
  ivec2 p = ivec2(gl_FragCoord.xy);
  vec4 c0 = texelFetch(u_normal_id, p, 0);
  float d0 = texelFetch(u_depth, p, 0).r;
  if (d0 >= 1.0 || u_radius <= 0) {
    o_normal_id = c0;
    return;
  }
  vec3 n0 = c0.xyz * 2.0 - 1.0;
  float z0 = linear_depth(d0);
  ivec2 size = textureSize(u_depth, 0);
  vec3 sum = vec3(0.0);
  float sigma_s = float(u_radius) * 0.75 + 0.25;
  float inv_2s2 = 1.0 / (2.0 * sigma_s * sigma_s);
  for (int y = -u_radius; y <= u_radius; ++y)
    for (int x = -u_radius; x <= u_radius; ++x) {
      ivec2 q = clamp(p + ivec2(x, y), ivec2(0), size - 1);
      float d = texelFetch(u_depth, q, 0).r;
      vec4 c = texelFetch(u_normal_id, q, 0);
      if (d >= 1.0 || abs(c.a - c0.a) > 0.5 / 255.0) continue;
      vec3 n = c.xyz * 2.0 - 1.0;
      float dz = (linear_depth(d) - z0) / u_sigma_depth;
      // Spatial and depth Gaussians in one exp; the normal term's 4th power by squaring (llvmpipe pays
      // for each transcendental on every pixel of the full preset).
      float cn = max(dot(n, n0), 0.0);
      cn *= cn;
      float w = exp(-float(x * x + y * y) * inv_2s2 - 0.5 * dz * dz) * (cn * cn);
      sum += w * n;
    }
  vec3 n = length(sum) > 1e-6 ? normalize(sum) : n0;
  o_normal_id = vec4(n * 0.5 + 0.5, c0.a);
}

#version 450 core
// Ballchain / atom impostor spheres: one camera-facing quad per instance, placed at the sphere's
// front so the fragment depth only grows (conservative depth) and sized to cover its silhouette.
struct Sphere {
  vec4 centre_radius;
  vec4 dc_c;
  uint chain;
  uint pad0, pad1, pad2;
};
layout(std430, binding = 0) readonly buffer Spheres { Sphere spheres[]; };
struct Chain {
  uint colour_offset;
  uint colour_count;
  float c_min, c_max, cap, sequential_mix, u0, u1, shade3d, halo, depth_scale, square_ends;
};
layout(std430, binding = 1) readonly buffer Chains { Chain chains[]; };

uniform mat4 u_view;
uniform mat4 u_proj;
uniform int u_instance_base;  // first instance of this draw (draws of a layer's spheres in chunks)

out vec3 v_pos_view;
flat out vec3 v_centre_view;
flat out float v_radius;
flat out vec4 v_dc_c_view;
flat out uint v_chain;

void main() {
  Sphere s = spheres[u_instance_base + gl_InstanceID];
  vec2 corner = vec2(float(gl_VertexID & 1) * 2.0 - 1.0, float(gl_VertexID >> 1) * 2.0 - 1.0);
  vec3 c = (u_view * vec4(s.centre_radius.xyz, 1.0)).xyz;
  float r = s.centre_radius.w;
  float d = max(length(c), r * 1.0001);
  float zc = min(c.z, -1e-4);
  float zf = min(zc + r * chains[s.chain].depth_scale, -1e-4);  // the front plane (view space looks down -z)
  float tan_a = r / sqrt(d * d - r * r);  // half-angle of the silhouette cone
  float cos_t = -zc / d;                  // angle between the view axis and the centre's direction
  float h = 1.05 * (-zf) * tan_a / (cos_t * cos_t);
  vec2 centre_on_plane = c.xy * (zf / zc);
  v_pos_view = vec3(centre_on_plane + corner * h, zf);
  v_centre_view = c;
  v_radius = r;
  v_dc_c_view = vec4(mat3(u_view) * s.dc_c.xyz, s.dc_c.w);
  v_chain = s.chain;
  gl_Position = u_proj * vec4(v_pos_view, 1.0);
}

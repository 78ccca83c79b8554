#version 450 core
#extension GL_ARB_conservative_depth : enable
// Ray-sphere intersection per fragment: exact depth, view-space normal, and the nucleotide
// coordinate c at the hit point, which picks the per-nucleotide colours (stripes with pixel-exact
// boundaries) and the progress-bar colour (sequential scheme).
struct Chain {
  uint colour_offset;
  uint colour_count;
  float c_min, c_max, cap, sequential_mix, u0, u1, shade3d, halo, depth_scale, square_ends;
};
layout(std430, binding = 1) readonly buffer Chains { Chain chains[]; };
layout(std430, binding = 2) readonly buffer Inside { uint inside[]; };
layout(std430, binding = 3) readonly buffer Contour { uint contour[]; };

uniform mat4 u_proj;
uniform vec4 u_edges;           // sequential scheme edges (correct | single | unbonded | incorrect)
uniform vec3 u_seq_colours[4];  // correct, single, unbonded, incorrect
uniform float u_halo_band;      // contour band on each side, as a fraction of the radius (0: none)
uniform float u_pixel_size;     // view-space size of one pixel at depth 1

in vec3 v_pos_view;
flat in vec3 v_centre_view;
flat in float v_radius;
flat in vec4 v_dc_c_view;
flat in uint v_chain;

layout(depth_greater) out float gl_FragDepth;
layout(location = 0) out vec4 o_normal_id;
layout(location = 1) out vec4 o_inside_halo;
layout(location = 2) out vec4 o_contour_shade;

vec3 sequential_colour(float u) {
  if (u < u_edges.x) return u_seq_colours[0];
  if (u < u_edges.y) return u_seq_colours[1];
  if (u < u_edges.z) return u_seq_colours[2];
  return u_seq_colours[3];
}

void main() {
  Chain ch = chains[v_chain];
  // Ray / ellipsoid (radius r across the view, r * depth_scale along it): a sphere in the space where
  // view z is divided by depth_scale.
  vec3 dir = normalize(v_pos_view);
  vec3 c = v_centre_view;
  vec3 squash = vec3(1.0, 1.0, 1.0 / ch.depth_scale);
  vec3 ds = dir * squash, cs = c * squash;
  // Distance of the ray from the centre as a vector difference, not b^2 - ac: flattened spheres are
  // far away in the squashed space and the quadratic form would cancel catastrophically.
  float len_ds = length(ds);
  vec3 dn = ds / len_ds;
  float proj = dot(cs, dn);
  vec3 off = cs - proj * dn;
  float disc = v_radius * v_radius - dot(off, off);
  if (disc < 0.0) discard;
  float t = (proj - sqrt(disc)) / len_ds;
  vec3 hit = t * dir;
  vec3 n = normalize((hit - c) * squash * squash);
  vec4 clip = u_proj * vec4(hit, 1.0);
  gl_FragDepth = clip.z / clip.w * 0.5 + 0.5;

  float cf = v_dc_c_view.w + dot(hit - c, v_dc_c_view.xyz);
  if (ch.square_ends > 0.5 && (cf < ch.c_min || cf > ch.c_max)) discard;
  // Inside a chain (not in its end caps) the surface is a tube: dropping the normal's component along
  // the chain hides the individual spheres.
  float dc_len = length(v_dc_c_view.xyz);
  // Distance of the ray from the tube's axis (inside a chain) or from the sphere's centre (caps, single
  // spheres), over the radius: 1 on the silhouette. The contour band is the outer u_halo_band of it, so
  // it keeps its share of the tube's width at any zoom.
  // NO_BAND: the variant for layers without a band (u_halo_band 0), which llvmpipe would otherwise pay
  // for on every pixel.
#ifndef NO_BAND
  float rho = sqrt(max(dot(off, off), 0.0)) / v_radius;
#endif
  if (dc_len > 0.0 && cf > ch.c_min && cf < ch.c_max) {
    vec3 t = v_dc_c_view.xyz / dc_len;
    vec3 radial = n - dot(n, t) * t;
    if (dot(radial, radial) > 1e-6) n = normalize(radial);
#ifndef NO_BAND
    vec3 across = cross(dir, t);
    float across_len = length(across);
    if (across_len > 0.05 && ch.depth_scale >= 1.0) rho = abs(dot(c, across)) / (across_len * v_radius);
#endif
  }
  // Band edge anti-aliased over one pixel.
  float band = 0.0;
#ifndef NO_BAND
  if (u_halo_band > 0.0) {
    float edge = 1.0 - u_halo_band;
    float pixel_rho = u_pixel_size * max(-hit.z, 1e-4) / v_radius;
    band = clamp((rho - edge) / max(pixel_rho, 1e-4) + 0.5, 0.0, 1.0);
  }
#endif
  uint idx = ch.colour_offset + uint(clamp(floor(cf + 0.5), 0.0, float(ch.colour_count - 1u)));
  vec3 in_col = unpackUnorm4x8(inside[idx]).rgb;
  vec3 ct_col = unpackUnorm4x8(contour[idx]).rgb;
  if (ch.sequential_mix > 0.5) {
    float span = max(ch.c_max - ch.c_min + 2.0 * ch.cap, 1e-6);
    float u = mix(ch.u0, ch.u1, clamp((cf - ch.c_min + ch.cap) / span, 0.0, 1.0));
    vec3 seq = sequential_colour(u);
    in_col = seq;
    ct_col = seq;
  }
  o_normal_id = vec4(n * 0.5 + 0.5, float(v_chain & 255u) / 255.0);
  o_inside_halo = vec4(in_col, ch.halo * band);
  o_contour_shade = vec4(ct_col, ch.shade3d);
}

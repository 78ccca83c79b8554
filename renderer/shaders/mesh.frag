#version 450 core
in vec3 v_normal_view;
flat in uint v_colour;
flat in uint v_contour;
flat in float v_halo;
flat in uint v_id;

layout(location = 0) out vec4 o_normal_id;
layout(location = 1) out vec4 o_inside_halo;
layout(location = 2) out vec4 o_contour_shade;

void main() {
  vec3 n = normalize(v_normal_view);
  if (!gl_FrontFacing) n = -n;
  o_normal_id = vec4(n * 0.5 + 0.5, float((v_id * 37u) & 255u) / 255.0);
  o_inside_halo = vec4(unpackUnorm4x8(v_colour).rgb, v_halo);
  o_contour_shade = vec4(unpackUnorm4x8(v_contour).rgb, 1.0);
}

#version 450 core
// Screen-space shading: head-light diffuse + ambient + specular, modulated by AO; blended with the
// flat colour by the chain's shade3d (level 1 is flat). Alpha carries the light factor for the halo.
uniform sampler2D u_normal_id;  // smoothed
uniform sampler2D u_inside_halo;
uniform sampler2D u_contour_shade;
uniform sampler2D u_ao;
uniform sampler2D u_depth;

layout(location = 0) out vec4 o_colour;

void main() {
  ivec2 p = ivec2(gl_FragCoord.xy);
  if (texelFetch(u_depth, p, 0).r >= 1.0) {
    o_colour = vec4(0.0);
    return;
  }
  vec3 n = normalize(texelFetch(u_normal_id, p, 0).xyz * 2.0 - 1.0);
  vec3 inside = texelFetch(u_inside_halo, p, 0).rgb;
  float shade3d = texelFetch(u_contour_shade, p, 0).a;
  float ao = texelFetch(u_ao, p, 0).r;
  vec3 l = normalize(vec3(-0.35, 0.55, 1.0));
  vec3 h = normalize(l + vec3(0.0, 0.0, 1.0));
  float diffuse = max(dot(n, l), 0.0);
  float light = (0.38 + 0.72 * diffuse) * ao;
  float s1 = max(dot(n, h), 0.0);  // its 48th power by squaring: s^16 * s^32
  float s2 = s1 * s1, s4 = s2 * s2, s8 = s4 * s4, s16 = s8 * s8;
  float spec = 0.22 * s16 * (s16 * s16) * ao;
  vec3 lit = inside * light + vec3(spec);
  o_colour = vec4(mix(inside, lit, shade3d), mix(1.0, light, shade3d) * 0.5);
}

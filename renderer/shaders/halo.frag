#version 450 core
// Contour colour as a post-processing halo: a band of u_width pixels along every silhouette edge
// (background, another chain, or a surface much farther away) takes the contour colour. Writes the
// layer's final colour with its opacity, blended over the layers below.
uniform sampler2D u_shaded;
uniform sampler2D u_normal_id;
uniform sampler2D u_inside_halo;
uniform sampler2D u_contour_shade;
uniform sampler2D u_depth;
uniform vec2 u_near_far;
uniform float u_width;           // internal pixels
uniform float u_depth_threshold; // world units
uniform float u_opacity;
uniform int u_inner_ring;        // also probe at half the width

layout(location = 0) out vec4 o_colour;

float linear_depth(float d) {
  float n = u_near_far.x, f = u_near_far.y;
  return 2.0 * n * f / (f + n - (d * 2.0 - 1.0) * (f - n));
}

bool is_edge(ivec2 q, ivec2 size, float id0, float z0) {
  if (any(lessThan(q, ivec2(0))) || any(greaterThanEqual(q, size))) return true;
  float d = texelFetch(u_depth, q, 0).r;
  if (d >= 1.0) return true;
  if (abs(texelFetch(u_normal_id, q, 0).a - id0) > 0.5 / 255.0) return true;
  return linear_depth(d) - z0 > u_depth_threshold;
}

void main() {
  ivec2 p = ivec2(gl_FragCoord.xy);
  float d0 = texelFetch(u_depth, p, 0).r;
  if (d0 >= 1.0) discard;
  vec4 shaded = texelFetch(u_shaded, p, 0);
  float halo = texelFetch(u_inside_halo, p, 0).a;
  vec3 colour = shaded.rgb;
  if (halo > 0.0 && u_width >= 0.5) {
    ivec2 size = textureSize(u_depth, 0);
    float id0 = texelFetch(u_normal_id, p, 0).a;
    float z0 = linear_depth(d0);
    bool edge = false;
    const vec2 dirs[8] = vec2[](vec2(1, 0), vec2(-1, 0), vec2(0, 1), vec2(0, -1), vec2(0.7071, 0.7071),
                                vec2(-0.7071, 0.7071), vec2(0.7071, -0.7071), vec2(-0.7071, -0.7071));
    for (int i = 0; i < 8 && !edge; ++i) {
      edge = is_edge(p + ivec2(round(dirs[i] * u_width)), size, id0, z0) ||
             (u_inner_ring != 0 && u_width >= 2.0 && is_edge(p + ivec2(round(dirs[i] * u_width * 0.5)), size, id0, z0));
    }
    if (edge) {
      vec4 cs = texelFetch(u_contour_shade, p, 0);
      float light = mix(1.0, shaded.a * 2.0, cs.a);
      colour = mix(colour, cs.rgb * light, halo);
    }
  }
  o_colour = vec4(colour, u_opacity);
}

#version 450 core
// Anti-aliasing as a post filter (FXAA, after Lottes' FXAA 3 console variant): where the local luma
// contrast is high, the pixel is replaced by samples taken along the edge's direction. Axis-aligned
// edges stay sharp; stair-stepped silhouettes get intermediate colours. Pixels whose alpha is 0 (flat
// layers) are left alone.
uniform sampler2D u_colour;

layout(location = 0) out vec4 o_colour;

float luma(vec3 c) {
  return dot(c, vec3(0.299, 0.587, 0.114));
}

void main() {
  vec2 inv = 1.0 / vec2(textureSize(u_colour, 0));
  vec2 uv = gl_FragCoord.xy * inv;
  ivec2 p = ivec2(gl_FragCoord.xy), last = textureSize(u_colour, 0) - 1;
  vec4 m = texelFetch(u_colour, p, 0);
  if (m.a == 0.0) {  // flat, pixel-exact colour edges (the Progress Bar): left as drawn
    o_colour = vec4(m.rgb, 1.0);
    return;
  }
  float l_m = luma(m.rgb);
  float l_nw = luma(texelFetch(u_colour, clamp(p + ivec2(-1, 1), ivec2(0), last), 0).rgb);
  float l_ne = luma(texelFetch(u_colour, clamp(p + ivec2(1, 1), ivec2(0), last), 0).rgb);
  float l_sw = luma(texelFetch(u_colour, clamp(p + ivec2(-1, -1), ivec2(0), last), 0).rgb);
  float l_se = luma(texelFetch(u_colour, clamp(p + ivec2(1, -1), ivec2(0), last), 0).rgb);
  float l_min = min(l_m, min(min(l_nw, l_ne), min(l_sw, l_se)));
  float l_max = max(l_m, max(max(l_nw, l_ne), max(l_sw, l_se)));
  if (l_max - l_min < max(0.04, 0.125 * l_max)) {
    o_colour = vec4(m.rgb, 1.0);
    return;
  }
  vec2 dir = vec2(-((l_nw + l_ne) - (l_sw + l_se)), (l_nw + l_sw) - (l_ne + l_se));
  float reduce = max(0.25 * (l_nw + l_ne + l_sw + l_se) * (1.0 / 8.0), 1.0 / 128.0);
  dir = clamp(dir / (min(abs(dir.x), abs(dir.y)) + reduce), vec2(-8.0), vec2(8.0)) * inv;
  vec3 a = 0.5 * (texture(u_colour, uv - dir / 6.0).rgb + texture(u_colour, uv + dir / 6.0).rgb);
  vec3 b = 0.5 * a + 0.25 * (texture(u_colour, uv - 0.5 * dir).rgb + texture(u_colour, uv + 0.5 * dir).rgb);
  float l_b = luma(b);
  o_colour = vec4(l_b < l_min || l_b > l_max ? a : b, 1.0);
}

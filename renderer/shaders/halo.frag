#version 450 core
// Composites the layer: the shaded inside colour, with the contour (status) colour over the band the
// geometry pass marked (inside_halo.a: the band's weight, exact per pixel), over the layers below at
// the layer's opacity, blended in OKLab.
uniform sampler2D u_shaded;
uniform sampler2D u_inside_halo;
uniform sampler2D u_contour_shade;
uniform sampler2D u_depth;
#ifndef OPAQUE_LAYER  // the variant for opaque layers reads nothing below and needs no OKLab
uniform sampler2D u_below;  // accum: the layers drawn so far (this pixel only)
uniform float u_opacity;

vec3 mix_oklab(vec3 x, vec3 y, float t);  // oklab.frag
#endif

layout(location = 0) out vec4 o_colour;

void main() {
  ivec2 p = ivec2(gl_FragCoord.xy);
  if (texelFetch(u_depth, p, 0).r >= 1.0) discard;
  vec4 shaded = texelFetch(u_shaded, p, 0);
  float band = texelFetch(u_inside_halo, p, 0).a;
  vec4 cs = texelFetch(u_contour_shade, p, 0);
  float light = mix(1.0, shaded.a * 2.0, cs.a);
  vec3 colour = mix(shaded.rgb, cs.rgb * light, band);
#ifndef OPAQUE_LAYER
  if (u_opacity < 1.0) colour = mix_oklab(texelFetch(u_below, p, 0).rgb, colour, u_opacity);
#endif
  // Alpha: whether the anti-aliasing filter may touch the pixel (not the flat, pixel-exact Progress Bar).
  o_colour = vec4(colour, cs.a > 0.0 ? 1.0 : 0.0);
}

#version 450 core
// OKLab (Ottosson 2020), linked into the compositing shader (halo.frag): the same arithmetic as
// colours.cpp (srgb_to_oklab, oklab_to_srgb, mix_oklab), which the unit tests check.
vec3 srgb_to_linear(vec3 c) {
  return mix(c / 12.92, pow((c + 0.055) / 1.055, vec3(2.4)), greaterThan(c, vec3(0.04045)));
}

vec3 linear_to_srgb(vec3 c) {
  c = clamp(c, 0.0, 1.0);
  return mix(12.92 * c, 1.055 * pow(c, vec3(1.0 / 2.4)) - 0.055, greaterThan(c, vec3(0.0031308)));
}

vec3 srgb_to_oklab(vec3 srgb) {
  vec3 c = srgb_to_linear(srgb);
  vec3 lms = vec3(dot(c, vec3(0.4122214708, 0.5363325363, 0.0514459929)),
                  dot(c, vec3(0.2119034982, 0.6806995451, 0.1073969566)),
                  dot(c, vec3(0.0883024619, 0.2817188376, 0.6299787005)));
  lms = pow(max(lms, vec3(0.0)), vec3(1.0 / 3.0));
  return vec3(dot(lms, vec3(0.2104542553, 0.7936177850, -0.0040720468)),
              dot(lms, vec3(1.9779984951, -2.4285922050, 0.4505937099)),
              dot(lms, vec3(0.0259040371, 0.7827717662, -0.8086757660)));
}

vec3 oklab_to_linear(vec3 lab) {
  vec3 lms = vec3(dot(lab, vec3(1.0, 0.3963377774, 0.2158037573)),
                  dot(lab, vec3(1.0, -0.1055613458, -0.0638541728)),
                  dot(lab, vec3(1.0, -0.0894841775, -1.2914855480)));
  lms = lms * lms * lms;
  return vec3(dot(lms, vec3(4.0767416621, -3.3077115913, 0.2309699292)),
              dot(lms, vec3(-1.2684380046, 2.6097574011, -0.3413193965)),
              dot(lms, vec3(-0.0041960863, -0.7034186147, 1.7076147010)));
}

bool in_gamut(vec3 linear) {
  return all(greaterThanEqual(linear, vec3(-1e-4))) && all(lessThanEqual(linear, vec3(1.0 + 1e-4)));
}

vec3 oklab_to_srgb(vec3 lab) {
  return linear_to_srgb(oklab_to_linear(lab));
}

// Polar OKLab: lightness and chroma linear, hue along the shorter arc; a grey end takes the other's hue.
vec3 mix_oklab(vec3 x, vec3 y, float t) {
  if (t <= 0.0) return x;
  if (t >= 1.0) return y;
  vec3 p = srgb_to_oklab(x), q = srgb_to_oklab(y);
  float cp = length(p.yz), cq = length(q.yz);
  float hp = atan(p.z, p.y), hq = atan(q.z, q.y);
  if (cp < 1e-4) hp = hq;
  if (cq < 1e-4) hq = hp;
  float dh = hq - hp;
  dh -= 6.2831853 * floor(dh / 6.2831853 + 0.5);
  float l = mix(p.x, q.x, t), c = mix(cp, cq, t), h = hp + dh * t;
  vec2 dir = vec2(cos(h), sin(h));
  // Outside sRGB: the most chroma that fits, same lightness and hue (as colours.cpp).
  if (!in_gamut(oklab_to_linear(vec3(l, c * dir)))) {
    float lo = 0.0, hi = c;
    for (int i = 0; i < 12; ++i) {
      float m = 0.5 * (lo + hi);
      if (in_gamut(oklab_to_linear(vec3(l, m * dir)))) lo = m; else hi = m;
    }
    c = lo;
  }
  return oklab_to_srgb(vec3(l, c * dir));
}

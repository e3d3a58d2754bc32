#version 330 core
// The viewer's display transform. Colour mode mirrors renderer/io/tonemap.cpp step for step
// (exposure, tone curve, exact sRGB encoding; the 8-bit rounding is the framebuffer's), so the
// window and a snapshot's PNG show the same bytes for the same settings.
in vec2 vUv;
out vec4 fragColor;

uniform sampler2D uImage;      // linear RGB, RGB32F
uniform sampler2D uReference;  // linear RGB, RGB32F, same size (when uHasReference != 0)
uniform int uHasReference;
uniform float uExposureScale;  // 2^stops, computed on the CPU with exp2f as tonemap.cpp does
uniform int uCurve;            // 0: clamp, 1: ACES filmic (Narkowicz 2016)
uniform int uMode;             // 0 colour, 1 false colour, 2 ± difference, 3 relative error
uniform vec2 uFalseColorStops; // log2 luminance at the ramp's ends

const vec3 kLuminance = vec3(0.2126, 0.7152, 0.0722);  // Rec. 709, as math/vec.h

float toneCurve(float x) {
  if (!(x > 0.0)) return 0.0;
  if (uCurve == 1) {
    // Beyond 8 the curve is above 1: stopping keeps x^2 from overflowing to inf/inf.
    if (x >= 8.0) return 1.0;
    x = (x * (2.51 * x + 0.03)) / (x * (2.43 * x + 0.59) + 0.14);
  }
  return min(x, 1.0);
}

// IEC 61966-2-1, the exact piecewise encoding.
float srgbEncode(float v) {
  v = clamp(v, 0.0, 1.0);
  return v <= 0.0031308 ? 12.92 * v : 1.055 * pow(v, 1.0 / 2.4) - 0.055;
}

// NaN shows as 0 (tonemap.cpp counts and hides it); ±inf pass to the curve.
vec3 finiteOrZero(vec3 c) {
  return vec3(isnan(c.r) ? 0.0 : c.r, isnan(c.g) ? 0.0 : c.g, isnan(c.b) ? 0.0 : c.b);
}

vec3 displayColor(vec3 linear) {
  vec3 c = finiteOrZero(linear);
  return vec3(srgbEncode(toneCurve(c.r * uExposureScale)), srgbEncode(toneCurve(c.g * uExposureScale)),
              srgbEncode(toneCurve(c.b * uExposureScale)));
}

// Heat map, t in [0, 1]: black, blue, green, yellow, red at t = 0, 1/4, 1/2, 3/4, 1, linear in
// between. Display values, not sRGB-encoded: the ramp is a legend, not a light.
vec3 heat(float t) {
  const vec3 stops[5] = vec3[5](vec3(0.0), vec3(0.0, 0.0, 1.0), vec3(0.0, 1.0, 0.0), vec3(1.0, 1.0, 0.0),
                                vec3(1.0, 0.0, 0.0));
  float x = clamp(t, 0.0, 1.0) * 4.0;
  int i = min(int(floor(x)), 3);
  return mix(stops[i], stops[i + 1], x - float(i));
}

// log2 of a positive value placed between the legend's stops; 0 for zero, negative or NaN.
float logPosition(float value, vec2 stops) {
  if (!(value > 0.0)) return 0.0;
  return clamp((log2(value) - stops.x) / (stops.y - stops.x), 0.0, 1.0);
}

void main() {
  vec3 image = texture(uImage, vUv).rgb;
  if (uMode == 1) {
    fragColor = vec4(heat(logPosition(dot(finiteOrZero(image), kLuminance), uFalseColorStops)), 1.0);
    return;
  }
  if (uHasReference != 0 && (uMode == 2 || uMode == 3)) {
    vec3 reference = finiteOrZero(texture(uReference, vUv).rgb);
    vec3 difference = finiteOrZero(image) - reference;
    if (uMode == 2) {
      // Signed luminance difference: red where the image is brighter, blue where darker.
      float d = dot(difference, kLuminance) * uExposureScale;
      float v = srgbEncode(toneCurve(abs(d)));
      fragColor = vec4(d > 0.0 ? v : 0.0, 0.0, d < 0.0 ? v : 0.0, 1.0);
    } else {
      // Relative error per pixel as metrics/error_metrics.h weighs it, |x - ref| / (ref + 1e-2),
      // on a heat ramp from 2^-10 to 1.
      float e = dot(abs(difference), kLuminance) / (dot(reference, kLuminance) + 1e-2);
      fragColor = vec4(heat(logPosition(e, vec2(-10.0, 0.0))), 1.0);
    }
    return;
  }
  fragColor = vec4(displayColor(image), 1.0);
}

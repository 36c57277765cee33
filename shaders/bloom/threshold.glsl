// The bloom's soft threshold (the quadratic knee of Unity's and Call of Duty's bloom): the part
// of a colour that scatters. Below threshold − knee nothing, above threshold + knee everything
// past the threshold, a quadratic blend between, all scaled on the colour's brightest channel so
// hue is kept. threshold 0 is the identity (every pixel scatters: an energy-conserving blur).
#ifndef FACET_BLOOM_THRESHOLD_GLSL
#define FACET_BLOOM_THRESHOLD_GLSL

vec3 bloom_scatter(vec3 c, float threshold, float knee) {
    if (threshold <= 0.0) return c;
    float bright = max(c.r, max(c.g, c.b));
    float soft = clamp(bright - threshold + knee, 0.0, 2.0 * knee);
    soft = soft * soft / (4.0 * knee + 1e-5);
    float w = max(soft, bright - threshold) / max(bright, 1e-5);
    return c * w;
}

#endif

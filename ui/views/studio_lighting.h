// The viewport's lighting as a GLSL function shared by its shaders (the stick figure's capsules
// and spheres, the skinned character): a three-light studio setup in view space (key, fill, rim)
// plus a hemisphere ambient, so a body reads well from every orbit angle.
#pragma once

namespace choros::ui {

// vec3 StudioLight(base colour, unit normal n, unit direction to the eye v, gains = (ambient,
// hemisphere, key diffuse), highlights = (specular, rim)): the display colour.
inline constexpr const char* kStudioLightingGlsl = R"(
vec3 StudioLight(vec3 base, vec3 n, vec3 v, vec3 gains, vec2 highlights) {
  vec3 key = normalize(vec3(0.45, 0.75, 0.55));
  vec3 fill = normalize(vec3(-0.7, 0.1, 0.4));
  float diffuse = max(dot(n, key), 0.0);
  float fill_light = max(dot(n, fill), 0.0) * 0.30;
  float hemi = 0.5 + 0.5 * n.y;
  float specular = pow(max(dot(n, normalize(key + v)), 0.0), 40.0) * highlights.x;
  float rim = pow(1.0 - max(dot(n, v), 0.0), 3.0) * highlights.y;
  vec3 color = base * (gains.x + gains.y * hemi + gains.z * diffuse + fill_light)
             + vec3(specular) + rim * vec3(0.55, 0.65, 0.80);
  return pow(color, vec3(1.0 / 1.1));
}
)";

}  // namespace choros::ui

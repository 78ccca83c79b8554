#version 450 core
// Instanced unit meshes (spheres/ellipsoids, cylinders) for the detailed levels.
struct Instance {
  mat4 model;
  uint colour;
  uint contour;
  float halo;
  float pad;
};
layout(std430, binding = 4) readonly buffer Instances { Instance instances[]; };

layout(location = 0) in vec3 a_position;
layout(location = 1) in vec3 a_normal;

uniform mat4 u_view;
uniform mat4 u_proj;

out vec3 v_normal_view;
flat out uint v_colour;
flat out uint v_contour;
flat out float v_halo;
flat out uint v_id;

void main() {
  Instance inst = instances[gl_InstanceID];
  mat3 m = mat3(u_view) * mat3(inst.model);
  // Inverse transpose up to a positive factor (the fragment shader normalises): the cofactor matrix,
  // three cross products instead of a general inverse per vertex.
  v_normal_view = mat3(cross(m[1], m[2]), cross(m[2], m[0]), cross(m[0], m[1])) * a_normal;
  v_colour = inst.colour;
  v_contour = inst.contour;
  v_halo = inst.halo;
  v_id = uint(gl_InstanceID);
  gl_Position = u_proj * (u_view * (inst.model * vec4(a_position, 1.0)));
}

#pragma once
// A linked GLSL program from composed vertex and fragment stages. Compile or link failures are
// bugs (the shaders ship with the binary): they throw InternalError with the annotated log.

#include "core/gl/objects.h"
#include "shaders/shader_composer.h"

#include <glm/glm.hpp>

#include <string>
#include <unordered_map>

namespace cornrow::core::gl {

class Program {
public:
    Program(const shaders::ComposedShader& vertex, const shaders::ComposedShader& fragment, std::string label);

    void use() const { glUseProgram(program_.name()); }
    GLuint name() const { return program_.name(); }
    const std::string& label() const { return label_; }

    // Setters act on the program in use (GL 3.3 has no glProgramUniform): call use() first.
    // Unknown names are ignored, as GL does for uniforms the compiler removed.
    void set(const char* uniform, int v) const;
    void set(const char* uniform, float v) const;
    void set(const char* uniform, const glm::vec2& v) const;
    void set(const char* uniform, const glm::vec3& v) const;
    void set(const char* uniform, const glm::vec4& v) const;
    void set(const char* uniform, const glm::mat3& v) const;
    void set(const char* uniform, const glm::mat4& v) const;

private:
    GLint location(const char* uniform) const;

    ProgramName program_;
    std::string label_;
    mutable std::unordered_map<std::string, GLint> locations_;
};

}  // namespace cornrow::core::gl

#include "core/gl/program.h"

#include "core/error.h"

#include <glm/gtc/type_ptr.hpp>

#include <vector>

namespace cornrow::core::gl {

namespace {

ShaderName compile(GLenum stage, const shaders::ComposedShader& source, const std::string& label)
{
    ShaderName shader(glCreateShader(stage));
    const char* text = source.text.c_str();
    glShaderSource(shader.name(), 1, &text, nullptr);
    glCompileShader(shader.name());
    GLint ok = GL_FALSE;
    glGetShaderiv(shader.name(), GL_COMPILE_STATUS, &ok);
    if (!ok) {
        GLint length = 0;
        glGetShaderiv(shader.name(), GL_INFO_LOG_LENGTH, &length);
        std::vector<char> log(static_cast<std::size_t>(std::max(length, 1)));
        glGetShaderInfoLog(shader.name(), length, nullptr, log.data());
        throw InternalError(label + ": " + (stage == GL_VERTEX_SHADER ? "vertex" : "fragment") +
                            " shader does not compile: " + source.annotateLog(log.data()));
    }
    return shader;
}

}  // namespace

Program::Program(const shaders::ComposedShader& vertex, const shaders::ComposedShader& fragment, std::string label)
    : program_(glCreateProgram()), label_(std::move(label))
{
    const ShaderName vs = compile(GL_VERTEX_SHADER, vertex, label_);
    const ShaderName fs = compile(GL_FRAGMENT_SHADER, fragment, label_);
    glAttachShader(program_.name(), vs.name());
    glAttachShader(program_.name(), fs.name());
    glLinkProgram(program_.name());
    glDetachShader(program_.name(), vs.name());
    glDetachShader(program_.name(), fs.name());
    GLint ok = GL_FALSE;
    glGetProgramiv(program_.name(), GL_LINK_STATUS, &ok);
    if (!ok) {
        GLint length = 0;
        glGetProgramiv(program_.name(), GL_INFO_LOG_LENGTH, &length);
        std::vector<char> log(static_cast<std::size_t>(std::max(length, 1)));
        glGetProgramInfoLog(program_.name(), length, nullptr, log.data());
        throw InternalError(label_ + ": program does not link: " + std::string(log.data()));
    }
}

GLint Program::location(const char* uniform) const
{
    const auto it = locations_.find(uniform);
    if (it != locations_.end())
        return it->second;
    const GLint loc = glGetUniformLocation(program_.name(), uniform);
    locations_.emplace(uniform, loc);
    return loc;
}

void Program::set(const char* u, int v) const { glUniform1i(location(u), v); }
void Program::set(const char* u, float v) const { glUniform1f(location(u), v); }
void Program::set(const char* u, const glm::vec2& v) const
{
    glUniform2fv(location(u), 1, glm::value_ptr(v));
}
void Program::set(const char* u, const glm::vec3& v) const
{
    glUniform3fv(location(u), 1, glm::value_ptr(v));
}
void Program::set(const char* u, const glm::vec4& v) const
{
    glUniform4fv(location(u), 1, glm::value_ptr(v));
}
void Program::set(const char* u, const glm::mat3& v) const
{
    glUniformMatrix3fv(location(u), 1, GL_FALSE, glm::value_ptr(v));
}
void Program::set(const char* u, const glm::mat4& v) const
{
    glUniformMatrix4fv(location(u), 1, GL_FALSE, glm::value_ptr(v));
}

}  // namespace cornrow::core::gl

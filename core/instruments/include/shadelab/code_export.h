// code_export.h — a scene as source code: "copy as GLSL" and "copy as C++" (the Export window).
//
// Contract:
//  * Every number is written with round-trip precision: the shortest decimal that reads back as the
//    same double (std::to_chars), always with a '.' or an exponent, so it is a floating-point literal
//    in both GLSL and C++ ("1.0", "0.24725", "1e-07"). A C++ compiler reads it back exactly; GLSL
//    reads it as the nearest float, which is what a float uniform holds anyway.
//  * exportGlsl: uniform declarations with initialisers holding the current values (GLSL 4.10 allows
//    initialisers on uniforms; an application that sets a uniform overrides it), for the material,
//    the ambient light, the options, and one array per light field ("u_light_position[N]", ...).
//    The text is plain ASCII (GLSL's character set), the scene's name included (other characters
//    become '?'). No lights: the arrays are left out (GLSL has no zero-length arrays) and
//    SHADELAB_LIGHT_COUNT is 0.
//    The uniforms u_ka, u_kd, u_ks and u_shininess hold the first object's material; every object's
//    material follows as constant arrays in scene.objects order (SHADELAB_OBJECT_KA, _KD, _KS,
//    _SHININESS, SHADELAB_OBJECT_COUNT entries), each entry named in a comment line
//    `// [i] "<object name>": <material library name, or custom>`.
//  * exportCpp: one C++20 statement `shadelab::Scene <variable>{...};` with designated initialisers
//    for every field of scene.h's structs, in declaration order, so it compiles against scene.h
//    and reproduces the scene exactly (== compares equal). Strings are escaped as C++ literals.
//  * A non-finite number (which no valid preset holds) cannot be written as a literal:
//    CodeExportError names the field ("lights[1].color: nan is not a finite number").
#pragma once

#include "shadelab/scene.h"

#include <stdexcept>
#include <string>
#include <string_view>

namespace shadelab {

class CodeExportError : public std::invalid_argument {
public:
    using std::invalid_argument::invalid_argument;
};

// The literal text of one finite double, as both exporters write it. Throws CodeExportError (naming
// `field`) for NaN or infinity.
std::string exportNumber(double value, std::string_view field = "value");

std::string exportGlsl(const Scene& scene);

// `variable` must be a C++ identifier (letters, digits, '_', not starting with a digit); otherwise
// CodeExportError.
std::string exportCpp(const Scene& scene, std::string_view variable = "scene");

}  // namespace shadelab

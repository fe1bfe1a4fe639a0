// Must NOT compile: a target that links only shadelab_model cannot see a GL header. The ctest
// `layering.model_cannot_include_gl` builds this file and passes when the compiler cannot find
// shadelab/renderer.h, which proves the one-way dependencies are enforced by the build.
#include "shadelab/scene.h"
#include "shadelab/renderer.h"

int main() { return 0; }

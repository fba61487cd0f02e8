#pragma once
// A GLSL program compiled and linked in the current GL context, for every
// drawing on the OSMesa context (the disk renderer, the workbench's ImGui
// renderer). Throws RenderError with the compiler's or linker's log, naming
// `what` ("disk renderer: the force line program").
#include <string>

namespace crater::render {

// Returns the program's GL name; the shaders are deleted once linked.
unsigned link_program(const char* vertex_source, const char* fragment_source, const std::string& what);

}  // namespace crater::render

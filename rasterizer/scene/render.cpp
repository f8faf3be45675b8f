#include "render.hpp"

namespace glass {

// Placeholder until the renderer lands.
RenderResult render(const Scene&, const RenderOptions&) { throw Error("render: not built yet"); }
RenderResult render_outputs(const Scene&, const RenderOptions&) { throw Error("render_outputs: not built yet"); }

}  // namespace glass

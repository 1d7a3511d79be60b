#pragma once
// The two renders of a snapshot: its force network (Fig. 11) and its grains. Each returns the image at
// the size asked for; the caller writes it (write_png) and prints the stats.
#include "render/image.hpp"
#include "render/scene.hpp"

namespace pendular::render {

Image render_network(const SnapshotScene& scene, const NetworkOptions& network, const ViewOptions& view,
                     RenderStats* stats = nullptr);

Image render_grains(const SnapshotScene& scene, const GrainOptions& grains, const ViewOptions& view,
                    RenderStats* stats = nullptr);

// The colours the renders use, for the tests and the legends.
namespace colours {
inline constexpr float compressive[3] = {0.78f, 0.12f, 0.10f};
inline constexpr float tensile[3] = {0.10f, 0.36f, 0.85f};
inline constexpr float background[3] = {1.0f, 1.0f, 1.0f};
}  // namespace colours

}  // namespace pendular::render

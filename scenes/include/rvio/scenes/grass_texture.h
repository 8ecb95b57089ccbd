// A tileable grass texture with structure at every scale, for the field's ground.
//
// MuJoCo's builtin textures mark random texels at one scale: a 3 cm speckle that the camera's
// pyramid levels 1-2 (where the filter tracks) average away, so a flight over the field found
// ~10 corners in the ground half of the image and tracked 1-5. Real grass is mown in stripes,
// grows in darker and paler tufts and shows soil in patches. Here the luminance is a sum of
// value-noise octaves,
//   n(u, v) = Σ_k a_k · noise_k(u, v) / Σ_k a_k,   cell c_k = size / 2^k px, a_k = (c_k / size)^0.2,
// each octave on a periodic lattice (so the tile repeats seamlessly), plus a per-texel blade
// speckle; soil shows where a coarse octave passes a threshold. Deterministic from the seed.
#pragma once

#include <cstdint>

#include "rvio/scenes/scene.h"

namespace rvio::scenes {

/// `size_px` × `size_px` texels (a power of two, at least 64).
TextureImage grassTexture(uint64_t seed, int size_px);

}  // namespace rvio::scenes

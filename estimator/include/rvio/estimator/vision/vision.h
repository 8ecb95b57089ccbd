// The vision front end in one include, and how the filter's image update uses it per frame.
//
//   pyramid.build(image.gray, 4);                                  // ImagePyramid
//   for each valid feature i (one IEKF update per feature, in slot order):
//     predicted pixel c = pi(mu_i) and J_pix = d c / d delta-mu (2x2, PinholeCamera)
//     in frame?        MultilevelPatch::fits(pyramid, c, 2, W_i)      else kNotInFrame
//     seeds            alignmentSeeds(c, J_pix P_mumu J_pix^T)         (multi-seed if > 10 px)
//     each iteration   r = reducePhotometric(pyramid, patch_i, c(x_k), W_i, {1, 2, 0.5, huber})
//                      residual y = r.b_red, H = -r.A_red J_pix J_feat, R = 400 I; r.valid
//                      false rejects the update (kFailedAlignment)
//     after the update patchError(pyramid, patch_i, c+, W_i, 1, 2) > 50  -> kFailedAlignment
//                      isDiscriminative(pyramid, patch_i, c+, W_i, probes, 1, 2)
//                      (probes: pixels of the bearing +-0.02 along both tangent axes)
//     statistics_i.record(status)
//   selectFeaturesToRemove(slots)                                   // then free those slots
//   shouldRefreshPatch(...) -> patch_i = MultilevelPatch::extract(pyramid, c+, 2, W_i)
//   if valid < 0.8 N: detectFeatures(pyramid, pixels of valid features, N - valid)
//                     new rho = initialInverseDistance(votes)
//   drawFeatureOverlay(image.gray, markers, caption)                // optional PNG per frame
//
// Sign convention (photometric.h): b_red(c + delta) ~= b_red(c) - A_red delta.
#pragma once

#include "rvio/estimator/vision/feature_detector.h"
#include "rvio/estimator/vision/feature_management.h"
#include "rvio/estimator/vision/feature_overlay.h"
#include "rvio/estimator/vision/feature_statistics.h"
#include "rvio/estimator/vision/image_pyramid.h"
#include "rvio/estimator/vision/patch.h"
#include "rvio/estimator/vision/patch_alignment.h"
#include "rvio/estimator/vision/photometric.h"

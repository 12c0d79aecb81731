// What this build of the command can do, fixed when it is configured
// (harness/CMakeLists.txt defines CLUSTERLAB_IMAGES).
#pragma once

#ifndef CLUSTERLAB_IMAGES
#error "CLUSTERLAB_IMAGES is defined by harness/CMakeLists.txt for clusterlab_harness and its users"
#endif

namespace clusterlab {

// Images (heatmaps, comparison sheets, EXR) need OpenImageIO. A build with
// the CMake option CLUSTERLAB_IMAGES=OFF, for compute nodes that lack it
// and its ~250 shared libraries, runs with --no-images only: validateOptions
// refuses anything else with kImagesNotBuilt before any work, and
// report/images_unavailable.cpp throws it if images are asked for anyway.
inline constexpr bool kImagesBuilt = CLUSTERLAB_IMAGES != 0;
inline constexpr char kImagesNotBuilt[] =
    "this clusterlab was built without OpenImageIO (CMake option CLUSTERLAB_IMAGES=OFF) and writes no images: "
    "pass --no-images";

}  // namespace clusterlab

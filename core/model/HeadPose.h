#pragma once
// HeadPose — the rigid head pose of one frame as ground truth records it (synthetic actor, session manifests,
// truth.csv). Relative to a default placement in which the canonical face frame is centred in the image and
// fills a fixed share of its height (see core/synth/PoseTransform.h for the exact transform).
namespace coart {

struct HeadPose {
    double dx = 0;     ///< horizontal offset of the face centre from its default position, image pixels (+ right)
    double dy = 0;     ///< vertical offset, image pixels (+ down)
    double roll = 0;   ///< in-plane rotation, degrees (+ clockwise on screen, i.e. image y down)
    double scale = 1;  ///< relative to the default face size
    double yaw = 0;    ///< degrees; rendered as horizontal foreshortening (cos yaw) — the paper's 2D setting
    double pitch = 0;  ///< degrees; rendered as vertical foreshortening (cos pitch)

    bool operator==(const HeadPose&) const = default;
};

} // namespace coart

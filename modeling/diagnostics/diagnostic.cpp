#include "diagnostics/diagnostic.h"

namespace sf {

const char* codeName(Code code) {
  switch (code) {
    case Code::NotJson: return "not-json";
    case Code::WrongFormat: return "wrong-format";
    case Code::UnsupportedVersion: return "unsupported-version";
    case Code::MissingField: return "missing-field";
    case Code::WrongType: return "wrong-type";
    case Code::BadValue: return "bad-value";
    case Code::UnsupportedUnits: return "unsupported-units";
    case Code::UnknownField: return "unknown-field";
    case Code::UnknownView: return "unknown-view";
    case Code::DuplicateId: return "duplicate-id";
    case Code::TooFewPoints: return "too-few-points";
    case Code::TooManyPoints: return "too-many-points";
    case Code::NonFiniteCoordinate: return "non-finite-coordinate";
    case Code::CoordinateOutOfRange: return "coordinate-out-of-range";
    case Code::SilhouetteNotClosed: return "silhouette-not-closed";
    case Code::SilhouetteSelfIntersecting: return "silhouette-self-intersecting";
    case Code::SilhouetteZeroArea: return "silhouette-zero-area";
    case Code::TooFewSilhouetteViews: return "too-few-silhouette-views";
    case Code::ViewsDisagree: return "views-disagree";
    case Code::PairUnknown: return "pair-unknown";
    case Code::PairSameView: return "pair-same-view";
    case Code::PairTypeMismatch: return "pair-type-mismatch";
    case Code::PairNotSymmetric: return "pair-not-symmetric";
    case Code::PairOnSilhouette: return "pair-on-silhouette";
    case Code::FeatureOutsideSilhouette: return "feature-outside-silhouette";
    case Code::MissingBackground: return "missing-background";
    case Code::HullEmpty: return "hull-empty";
    case Code::HullFailed: return "hull-failed";
    case Code::BorderEnclosesNothing: return "border-encloses-nothing";
    case Code::PairNoOverlap: return "pair-no-overlap";
    case Code::FeatureMissesModel: return "feature-misses-model";
    case Code::SeamSeparatesNothing: return "seam-separates-nothing";
    case Code::TessellationFailed: return "tessellation-failed";
    case Code::MeshQualityRelaxed: return "mesh-quality-relaxed";
    case Code::TrimRemovedEverything: return "trim-removed-everything";
    case Code::PanelNotDisk: return "panel-not-disk";
    case Code::PanelCut: return "panel-cut";
    case Code::UnfoldFallback: return "unfold-fallback";
    case Code::OutlineNotTrued: return "outline-not-trued";
    case Code::UnfoldFailed: return "unfold-failed";
    case Code::ErrorMapNotRendered: return "errormap-not-rendered";
    case Code::Cancelled: return "cancelled";
    case Code::TimeBudgetExceeded: return "time-budget-exceeded";
    case Code::MemoryBudgetExceeded: return "memory-budget-exceeded";
    case Code::LoopStopped: return "loop-stopped";
    case Code::ConstraintNotMet: return "constraint-not-met";
    case Code::PatternDistorted: return "pattern-distorted";
    case Code::SeamSidesDiffer: return "seam-sides-differ";
    case Code::PatternOverlaps: return "pattern-overlaps";
    case Code::ConditioningSkipped: return "conditioning-skipped";
    case Code::PieceOffModel: return "piece-off-model";
    case Code::PiecesShareAPanel: return "pieces-share-a-panel";
    case Code::NotSymmetric: return "not-symmetric";
    case Code::FoldNoRoom: return "fold-no-room";
    case Code::ModelUnreadable: return "model-unreadable";
    case Code::ModelRepaired: return "model-repaired";
    case Code::NonManifoldEdge: return "non-manifold-edge";
    case Code::PanelNotOrientable: return "panel-not-orientable";
    case Code::Io: return "io-error";
    case Code::Internal: return "internal-error";
  }
  return "internal-error";
}

}  // namespace sf

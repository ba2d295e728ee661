# The geometry pipeline: no Qt here. CGAL stays in .cpp files (the hull, the tessellation, outlines
# and projections, LSCM) behind CGAL-free public headers (the hull's own exact_mesh.h is the one
# header with CGAL, included inside hull/ only), so that only those translation units pay for it.
add_library(sketchfold_modeling STATIC
  diagnostics/diagnostic.cpp
  sketch/sketch.cpp
  sketch/view_frame.cpp
  sketch/outline.cpp
  sketch/validate_sketch.cpp
  sketch/freehand.cpp
  sketch/conditioning.cpp
  sketch/conditioning_extents.cpp
  sketch/conditioning_levels.cpp
  sketch/conditioning_strokes.cpp
  sketch/conditioning_loops.cpp
  sketch/conditioning_ends.cpp
  sketch/stroke_loops.cpp
  sketch/symmetry.cpp
  sketch/stroke_snapping.cpp
  sketch/outline_seams.cpp
  mesh/model_mesh.cpp
  mesh/quiet_openmesh.cpp
  mesh/mirror_symmetry.cpp
  hull/view_region.cpp
  hull/extrusion.cpp
  hull/hull_provenance.cpp
  hull/border_trim.cpp
  hull/exact_to_model.cpp
  hull/pass_through_vertices.cpp
  hull/symmetry_plane.cpp
  hull/visual_hull.cpp
  silhouette/projection.cpp
  tessellate/curve_reconstruction.cpp
  tessellate/hull_sheets.cpp
  tessellate/feature_curves.cpp
  tessellate/outline_wall.cpp
  tessellate/crease_seams.cpp
  tessellate/sheet_mesher.cpp
  tessellate/panels.cpp
  tessellate/border_tags.cpp
  tessellate/constraint_chains.cpp
  tessellate/sheet_on_chains.cpp
  tessellate/assemble_tessellation.cpp
  tessellate/tessellation.cpp
  tessellate/mirror_halves.cpp
  smooth/taubin_smoothing.cpp
  develop/angle_defect.cpp
  develop/hold_on_hull.cpp
  deform/as_2d_as_possible.cpp
  develop/cone_fitting.cpp
  develop/local_flattening.cpp
  develop/developability_polish.cpp
  develop/polish_constraints.cpp
  silhouette/zippering.cpp
  silhouette/silhouette_matching.cpp
  silhouette/constraint_figures.cpp
  folds/fold_initialization.cpp
  optimize/optimization_loop.cpp
  refine/pattern_refinement.cpp
  unfold/panel_cut.cpp
  unfold/panel_paths.cpp
  unfold/disk_cut.cpp
  unfold/abf_plus_plus.cpp
  unfold/angles_to_positions.cpp
  unfold/distortion_hint.cpp
  unfold/lscm.cpp
  unfold/outline_truing.cpp
  unfold/pattern_figures.cpp
  unfold/pattern_layout.cpp
  unfold/seam_suggestion.cpp
  unfold/unfolding.cpp
  suggest/cut_suggestion.cpp
  suggest/outline_seam_cuts.cpp
  cutting/allowance.cpp
  cutting/cutting_pattern.cpp
  cutting/piece_names.cpp
  pipeline/memory_use.cpp
  pipeline/pipeline.cpp
  import/mesh_repair.cpp
  pipeline/flatten_model.cpp
)
target_include_directories(sketchfold_modeling PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(sketchfold_modeling
  PUBLIC Eigen3::Eigen OpenMeshCore
  PRIVATE CGAL::CGAL SuiteSparse::CHOLMOD Ceres::ceres PkgConfig::Clipper)
target_compile_definitions(sketchfold_modeling PUBLIC _USE_MATH_DEFINES)
set_source_files_properties(unfold/lscm.cpp PROPERTIES COMPILE_DEFINITIONS CGAL_EIGEN3_ENABLED)  # its LSCM solver
# CGAL's 2D mesher keeps its assertions in release builds: where an input defeats it (a fuzz
# input: "n == zone.fh" in Refine_edges.h) it then throws, which meshSheet reports, instead of
# running on into a segfault.
set_source_files_properties(tessellate/sheet_mesher.cpp PROPERTIES COMPILE_OPTIONS "-UNDEBUG")

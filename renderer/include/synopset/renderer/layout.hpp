#pragma once
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

namespace synopset::renderer {

/// One schematic control point: nucleotide `k` of the strand sits at `p`. Between consecutive points
/// the strand runs straight with its nucleotides spaced evenly (SPEC §2).
struct LayoutPoint {
  int k = 0;  ///< 0-based nucleotide index along the strand, 5' -> 3' (after resolve_layout)
  glm::vec3 p{0.0f};
};

/// Control points of one strand, sorted by k; empty when the layout says nothing about the strand.
struct StrandLayout {
  std::vector<LayoutPoint> points;
};

/// A schematic layout: one entry per scene strand (same index as Scene::strands).
struct Layout {
  std::vector<StrandLayout> strands;
  /// True when no strand has a control point.
  bool empty() const;
};

/// A layout file as written (k counts in the strand's file order, 1-based strand ids).
struct LayoutFile {
  struct Entry {
    int strand_id = 0;
    std::size_t line = 0;  ///< 1-based line in the file
    std::vector<LayoutPoint> points;
  };
  std::string file;
  std::vector<Entry> entries;
};

/// A layout file is malformed or disagrees with the topology. what() reads "file:line: message".
class LayoutError : public std::runtime_error {
 public:
  LayoutError(const std::string& file, std::size_t line, const std::string& message);
  std::size_t line() const { return line_; }

 private:
  std::size_t line_;
};

/// Parses `.finalShape` / `.finalShape3D` text: per line a strand id then groups `k x y z`, separated
/// by tabs or blanks; CRLF, trailing tabs, blank lines and a missing final newline are accepted.
/// Throws LayoutError ("file:line: ...") on anything else.
LayoutFile parse_layout(std::string_view text, const std::string& file);
/// Reads and parses a layout file; throws LayoutError also when it cannot be read.
LayoutFile read_layout(const std::filesystem::path& path);

/// What resolve_layout needs to know about a strand.
struct StrandShape {
  int id = 0;                    ///< 1-based strand id
  int length = 0;                ///< nucleotides
  bool file_order_3to5 = false;  ///< true for classic topologies (k in the file counts from the 3' end)
};

/// Maps a parsed file onto the strands (index = position in `strands`), converting k to 5'->3' order
/// and sorting. Throws LayoutError for an unknown strand id, a duplicate strand or k out of range.
Layout resolve_layout(const LayoutFile& file, const std::vector<StrandShape>& strands);

/// How normalised 2D layout coordinates map to output pixels (origin bottom-left, +y up):
/// pixel = offset + scale * (x, y). The layout's bounding box is fitted into the viewport minus
/// `margin` (fraction of the smaller side on each border), aspect kept, centred.
struct Fit2d {
  float scale = 1.0f;
  glm::vec2 offset{0.0f};
  glm::vec2 to_pixels(glm::vec2 xy) const { return offset + scale * xy; }
};
Fit2d fit_layout2d(const Layout& layout, int width, int height, float margin = 0.08f);

/// Scales a normalised 3D layout so its bounding radius equals `structure_radius` (world units) and
/// centres it on the origin (SPEC §2).
Layout layout3d_to_world(const Layout& normalised, float structure_radius);

/// Largest distance of a point from the centroid of `positions` (0 for none).
float bounding_radius(const std::vector<glm::vec3>& positions);

/// Per-nucleotide points of a layout (index = position in `strand_nucleotides`; a strand the layout
/// leaves out gets none): the control points with the nucleotides between them spaced evenly (SPEC §2).
std::vector<std::vector<glm::vec3>> layout_nucleotide_points(
    const Layout& layout, const std::vector<std::vector<std::int32_t>>& strand_nucleotides);

/// Rigid fit of a 3D layout (world units) to the structure (issue 18): the proper rotation (Kabsch, no
/// scale) that best maps the layout's nucleotides onto `structure` (per-nucleotide positions, e.g. the
/// rotated design configuration), applied about the layout's nucleotide centroid, which lands on the
/// origin. 3 -> 4 and 4 -> 5 then move strands into place instead of turning the whole layout.
Layout align_layout3d(const Layout& layout, const std::vector<std::vector<std::int32_t>>& strand_nucleotides,
                      const std::vector<glm::vec3>& structure);

/// Rigid fit of a normalised 2D layout to the structure seen by the front camera (issue 18): the turn
/// about the image normal that best maps the layout's nucleotides (x, y) onto `structure`'s (x, y; per
/// nucleotide, in the world frame), about their centroids. A drawing whose mirror image fits clearly
/// better (correlation higher by kMirrorMargin: a file drawn with y pointing down, or seen from the
/// back) is mirrored in x first, as a reading of the file's axes. The result is centred on the
/// nucleotides' centroid and normalised to [-1, 1] again.
/// Nothing to pair (no strand in range): the layout unchanged.
Layout align_layout2d(const Layout& layout, const std::vector<std::vector<std::int32_t>>& strand_nucleotides,
                      const std::vector<glm::vec3>& structure);
/// How much better (in normalised correlation, 0..1) a mirrored 2D layout must fit to be mirrored.
inline constexpr float kMirrorMargin = 0.1f;

/// Number of proper crossings between segments of a layout seen in 2D (its x, y): pairs of segments
/// of different strands, or non-adjacent segments of one strand, whose interiors cross.
int count_crossings(const Layout& layout);

/// Automatic 3D layout (world units, centred on the origin): each strand's path along its duplex axes
/// in the design configuration, simplified by Douglas-Peucker with tolerance `tolerance` (world units).
/// `strand_nucleotides[s]` lists strand s's global indices 5'->3'; `design_positions` are
/// per-nucleotide positions of the design configuration. With designed partners (`partner`, per
/// nucleotide, -1 for none) the axis is the midpoint of each pair formed in the configuration, and the
/// path is simplified per helix stretch between crossovers (where the axis jumps to another helix), so
/// every crossover keeps both its corners (a staple is a U, not a V). Without partners (empty) the axis
/// is the path smoothed over about one helical turn, simplified as a whole.
Layout auto_layout3d(const std::vector<std::vector<std::int32_t>>& strand_nucleotides,
                     const std::vector<glm::vec3>& design_positions,
                     const std::vector<std::int32_t>& partner = {}, float tolerance = 1.5f);

/// Automatic 2D layout (normalised to [-1, 1]): the 3D layout as the front camera sees it (its x, y:
/// in the dataset's principal frame that is its best-fit plane, and the 2D and 3D layouts share one
/// orientation), then control points of different strands closer than a minimum spacing are pushed
/// apart.
Layout auto_layout2d(const Layout& layout3d);

/// The generated 2D layout of a structure without a 2D layout file: the front view of the paired 3D
/// layout, where staples are U shapes whose crossovers are rungs between helices, as origami is drawn.
/// When the design configuration is crumpled (e.g. Snodin's first frame) those rungs can cross other
/// strands; the layout then falls back to the pairless 3D layout's front view (V shapes) if that has
/// fewer crossings (count_crossings).
Layout generated_layout2d(const std::vector<std::vector<std::int32_t>>& strand_nucleotides,
                          const std::vector<glm::vec3>& design_positions,
                          const std::vector<std::int32_t>& partner);

}  // namespace synopset::renderer

// contact_sheet.h — sweeps of preset fields and the labelled grid image that shows every combination
// (`shadelab-render PRESET.json --sweep material.shininess=5,50 --sweep model=phong,blinn-phong`).
//
// Contract:
//  * A sweep is "FIELD=V1,V2,...". FIELD is a preset field path and each value a field value, as
//    field_edit.h defines them: "material.shininess", "lights[0].color", "lights[0].color[2]"; 5, 0.5,
//    true, "phong", [1,0,0], {...}, or a bare word (phong, blinn-phong) as a string. Values are split
//    at the commas outside brackets, braces and quotes, so "lights[0].color=[1,0,0],[0,1,0]" has two.
//  * planContactSheet writes each combination into the base scene's canonical JSON through a
//    FieldEditor (field_edit.h), which validates it with parsePreset, so every value gets the preset's
//    own checks and messages. A field the preset schema does not know
//    ("material.shinyness"), an array index past the end, a malformed value or a value parsePreset
//    refuses throws ContactSheetError naming the --sweep argument, the value and (from parsePreset)
//    the field. Nothing is clamped or skipped.
//  * Grid: the LAST sweep varies along the columns, the others along the rows; with three or more
//    sweeps the rows enumerate the product of the earlier sweeps, the first one varying slowest.
//    With a single sweep there is one row and no row labels.
//  * Limits: at most kMaxContactSheetCells cells and kMaxContactSheetSide pixels per side of the sheet;
//    beyond either, ContactSheetError says by how much and what to reduce.
//  * Pixels: the sheet is a linear float Image, top row first, like every Image. Each cell holds the
//    cell's render copied unchanged (same values, alpha included), so a cell can be compared exactly
//    with a single render of the same combination.
#pragma once

#include "shadelab/image.h"
#include "shadelab/mesh_fit.h"
#include "shadelab/scene.h"
#include "shadelab/text_raster.h"

#include <glm/vec3.hpp>

#include <cstddef>
#include <filesystem>
#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

namespace shadelab {

inline constexpr std::size_t kMaxContactSheetCells = 256;
inline constexpr int kMaxContactSheetSide = 8192;  // pixels; a float RGBA sheet of 8192² is 1 GiB
// Default cell size when a sheet is asked for without --size.
inline constexpr int kDefaultContactSheetCellWidth = 320;
inline constexpr int kDefaultContactSheetCellHeight = 240;

class ContactSheetError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

struct Sweep {
    std::string argument;             // as given, e.g. "material.shininess=5,10,50"
    std::string field;                // "material.shininess"
    std::string json_pointer;         // "/material/shininess"
    std::vector<std::string> values;  // each value as compact JSON: "5", "\"phong\"", "[1,0,0]"
    std::vector<std::string> labels;  // each value as a label shows it: "5", "phong", "[1,0,0]"
};

// Parses "FIELD=V1,V2,..." (see the contract). Throws ContactSheetError naming the argument: no '=',
// a malformed field path, an empty value, an unbalanced bracket or quote, or a value that is not JSON.
Sweep parseSweep(const std::string& argument);

struct ContactSheetCell {
    int row = 0;
    int column = 0;
    std::vector<std::size_t> value_indices;  // per sweep, the index of the value this cell uses
    Scene scene;                             // the validated scene of this combination
    ResolvedObjs resolved_objs;              // LoadedPreset::resolved(): each object's OBJ, the texture folder
};

struct ContactSheetPlan {
    std::string title;  // the base scene's name
    std::vector<Sweep> sweeps;
    int rows = 0;
    int columns = 0;
    std::vector<ContactSheetCell> cells;              // rows * columns, row by row
    std::vector<std::vector<std::string>> row_labels;  // per row, one line per row sweep: "field = value"
    std::vector<std::string> column_labels;           // per column: "field = value"

    const ContactSheetCell& cell(int row, int column) const;  // throws std::out_of_range
};

// Builds every combination of `sweeps` applied to `base` (the loaded preset with any command-line
// overrides already applied). `base_dir` resolves a relative OBJ path (the preset's folder);
// `source_name` prefixes parsePreset's messages (the preset's file name). Throws ContactSheetError
// (see the contract), also when no sweep is given, when two sweeps name the same or overlapping fields
// ("lights[0]" and "lights[0].color"), or when there would be more than `max_cells` cells.
ContactSheetPlan planContactSheet(const Scene& base, const std::vector<Sweep>& sweeps,
                                  const std::filesystem::path& base_dir, const std::string& source_name,
                                  std::size_t max_cells = kMaxContactSheetCells);

// Pixel rectangles, top-left origin (x right, y down), as Image rows are stored.
struct PixelRect {
    int x = 0, y = 0, width = 0, height = 0;
    bool operator==(const PixelRect&) const = default;
};

struct ContactSheetStyle {
    float title_pixel_height = 26.0f;
    float label_pixel_height = 18.0f;
    int margin = 12;   // around the whole sheet
    int padding = 6;   // between a label and its cell
    int gap = 4;       // between neighbouring cells
    glm::vec3 background{0.16f, 0.16f, 0.16f};  // linear
    glm::vec3 text{0.95f, 0.95f, 0.95f};         // linear
};

// The default style for a sheet written with or without the sRGB curve. Its colours are given as the
// values a linear PNG stores; for sRGB output they are decoded to linear first, so the grey background
// and the labels look the same in both.
ContactSheetStyle contactSheetStyleFor(bool srgb_output);

struct ContactSheetLayout {
    int width = 0;
    int height = 0;
    int cell_width = 0;
    int cell_height = 0;
    PixelRect title;                        // the title's line box
    std::vector<PixelRect> column_headers;  // per column, the line box of its label
    std::vector<PixelRect> row_headers;     // per row, the box of its label lines (empty: one sweep)
    std::vector<PixelRect> cells;           // per plan cell (same order), exactly cell_width x cell_height
};

// Places title, labels and cells. Columns widen (and rows grow) beyond the cell size only when a label
// needs the room, so no label is ever cut. Throws ContactSheetError when the sheet would exceed
// kMaxContactSheetSide, std::invalid_argument for a cell size below 1.
ContactSheetLayout layoutContactSheet(const ContactSheetPlan& plan, int cell_width, int cell_height, const Font& font,
                                      const ContactSheetStyle& style = {});

// Renders one cell's scene at the layout's cell size; the result must be exactly that size.
using ContactSheetCellRenderer = std::function<Image(const ContactSheetCell& cell, int width, int height)>;

// Draws the background and labels, then renders each cell in plan order and copies it into place (one
// cell image alive at a time). Throws std::runtime_error if a render has the wrong size, and passes on
// whatever render_cell throws.
Image renderContactSheet(const ContactSheetPlan& plan, const ContactSheetLayout& layout, const Font& font,
                         const ContactSheetCellRenderer& render_cell, const ContactSheetStyle& style = {});

}  // namespace shadelab

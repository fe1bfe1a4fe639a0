// contact_sheet.cpp — sweep parsing, applying sweeps to a preset's JSON, and the labelled grid.
//
// Sweeps are applied to the canonical JSON of the base scene (presetToJson writes every field, defaults
// included), not to the user's file: that way "model" can be swept even when the file leaves it out,
// and the command-line overrides (--shading, --model, ...) are already in the base. Every combination
// then goes through parsePreset, so validation and its messages are the preset loader's own.
#include "shadelab/contact_sheet.h"

#include "shadelab/field_edit.h"
#include "shadelab/preset.h"
#include "shadelab/srgb.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <memory>
#include <string_view>
#include <utility>

namespace shadelab {
namespace {

using Json = nlohmann::ordered_json;

std::string_view trim(std::string_view text) {
    const auto is_space = [](char c) { return std::isspace(static_cast<unsigned char>(c)) != 0; };
    while (!text.empty() && is_space(text.front())) text.remove_prefix(1);
    while (!text.empty() && is_space(text.back())) text.remove_suffix(1);
    return text;
}

// Splits the value list at the commas outside brackets, braces and double-quoted strings.
std::vector<std::string_view> splitValues(std::string_view list, const std::string& argument) {
    std::vector<std::string_view> values;
    std::vector<char> open;  // the closers we are waiting for
    bool in_string = false;
    bool escaped = false;
    std::size_t start = 0;
    for (std::size_t i = 0; i < list.size(); ++i) {
        const char c = list[i];
        if (in_string) {
            if (escaped) escaped = false;
            else if (c == '\\') escaped = true;
            else if (c == '"') in_string = false;
            continue;
        }
        if (c == '"') {
            in_string = true;
        } else if (c == '[' || c == '{') {
            open.push_back(c == '[' ? ']' : '}');
        } else if (c == ']' || c == '}') {
            if (open.empty() || open.back() != c) {
                throw ContactSheetError("--sweep " + argument + ": unbalanced '" + std::string(1, c) +
                                        "' in the values at \"" + std::string(list.substr(start)) + "\"");
            }
            open.pop_back();
        } else if (c == ',' && open.empty()) {
            values.push_back(list.substr(start, i - start));
            start = i + 1;
        }
    }
    if (in_string) throw ContactSheetError("--sweep " + argument + ": a quoted value is not closed");
    if (!open.empty()) {
        throw ContactSheetError("--sweep " + argument + ": '" + std::string(1, open.back()) +
                                "' missing at the end of the values");
    }
    values.push_back(list.substr(start));
    return values;
}

// Writes the given values into the base and validates it. `describe` names the combination in a
// message ("--sweep model=phong,x: value x").
LoadedPreset applyAndParse(const FieldEditor& editor, const std::vector<std::pair<const Sweep*, std::size_t>>& settings,
                           const std::filesystem::path& base_dir, const std::string& source_name,
                           const std::string& describe) {
    std::vector<FieldValue> values;
    for (const auto& [sweep, value_index] : settings) values.push_back({sweep->json_pointer, sweep->values[value_index]});
    try {
        return editor.apply(values, base_dir, source_name);
    } catch (const PresetError& error) {
        throw ContactSheetError(describe + ": " + error.what());
    } catch (const FieldEditError& error) {
        throw ContactSheetError(describe + ": " + error.what());
    }
}

}  // namespace

ContactSheetStyle contactSheetStyleFor(bool srgb_output) {
    ContactSheetStyle style;
    if (srgb_output) {
        for (glm::vec3* colour : {&style.background, &style.text}) {
            for (int channel = 0; channel < 3; ++channel) (*colour)[channel] = srgbDecode((*colour)[channel]);
        }
    }
    return style;
}

Sweep parseSweep(const std::string& argument) {
    Sweep sweep;
    sweep.argument = argument;
    const std::size_t equals = argument.find('=');
    if (equals == std::string::npos) {
        throw ContactSheetError("--sweep " + argument + ": expected FIELD=V1,V2,... (e.g. material.shininess=5,50)");
    }
    sweep.field = std::string(trim(std::string_view(argument).substr(0, equals)));
    try {
        sweep.json_pointer = fieldPathToJsonPointer(sweep.field);
    } catch (const FieldEditError& error) {
        throw ContactSheetError("--sweep " + argument + ": " + error.what());
    }
    const std::string_view list = trim(std::string_view(argument).substr(equals + 1));
    if (list.empty()) throw ContactSheetError("--sweep " + argument + ": no values after '='");

    const std::vector<std::string_view> tokens = splitValues(list, argument);
    for (std::size_t i = 0; i < tokens.size(); ++i) {
        const std::string token(trim(tokens[i]));
        if (token.empty()) {
            throw ContactSheetError("--sweep " + argument + ": value " + std::to_string(i + 1) + " of " +
                                    std::to_string(tokens.size()) + " is empty");
        }
        try {
            sweep.values.push_back(fieldValueJson(token));
        } catch (const FieldEditError& error) {
            throw ContactSheetError("--sweep " + argument + ": " + error.what());
        }
        const Json value = Json::parse(sweep.values.back());
        sweep.labels.push_back(value.is_string() ? value.get<std::string>() : token);
    }
    return sweep;
}

const ContactSheetCell& ContactSheetPlan::cell(int row, int column) const {
    if (row < 0 || row >= rows || column < 0 || column >= columns) {
        throw std::out_of_range("contact sheet cell (" + std::to_string(row) + ", " + std::to_string(column) +
                                ") is outside the " + std::to_string(rows) + " x " + std::to_string(columns) + " grid");
    }
    return cells[static_cast<std::size_t>(row) * static_cast<std::size_t>(columns) + static_cast<std::size_t>(column)];
}

ContactSheetPlan planContactSheet(const Scene& base, const std::vector<Sweep>& sweeps,
                                  const std::filesystem::path& base_dir, const std::string& source_name,
                                  std::size_t max_cells) {
    if (sweeps.empty()) throw ContactSheetError("a contact sheet needs at least one --sweep FIELD=V1,V2,...");
    for (std::size_t i = 0; i < sweeps.size(); ++i) {
        if (sweeps[i].values.empty()) throw ContactSheetError("--sweep " + sweeps[i].argument + ": no values");
        for (std::size_t k = 0; k < i; ++k) {
            const std::string& a = sweeps[k].json_pointer;
            const std::string& b = sweeps[i].json_pointer;
            if (fieldPointersOverlap(a, b)) {
                throw ContactSheetError("--sweep " + sweeps[i].argument + ": " + sweeps[i].field + " overlaps " +
                                        sweeps[k].field + " of the earlier --sweep " + sweeps[k].argument +
                                        "; sweep each field once");
            }
        }
    }

    // Count the cells before building any, so a huge request fails at once. The product is formed in
    // double: a dozen sweeps of long value lists would overflow size_t, but the message still needs it.
    double cell_total = 1.0;
    std::string product;
    for (const Sweep& sweep : sweeps) {
        product += (product.empty() ? "" : " x ") + std::to_string(sweep.values.size());
        cell_total *= static_cast<double>(sweep.values.size());
    }
    if (cell_total > static_cast<double>(max_cells)) {
        char count[32];
        std::snprintf(count, sizeof count, "%.0f", cell_total);
        throw ContactSheetError(std::string("the sweeps make ") + count + " cells (" + product + "), over the limit of " +
                                std::to_string(max_cells) + "; sweep fewer values");
    }
    const auto cell_count = static_cast<std::size_t>(cell_total);

    std::unique_ptr<FieldEditor> editor;
    try {
        editor = std::make_unique<FieldEditor>(base);
    } catch (const FieldEditError& error) {
        throw ContactSheetError(error.what());
    }

    // Each value on its own first, so a bad value is named alone rather than as part of a combination.
    for (const Sweep& sweep : sweeps) {
        try {
            if (sweep.json_pointer != fieldPathToJsonPointer(sweep.field)) {
                throw ContactSheetError("--sweep " + sweep.argument + ": json_pointer does not match the field " + sweep.field);
            }
            editor->checkField(sweep.field);
        } catch (const FieldEditError& error) {
            throw ContactSheetError("--sweep " + sweep.argument + ": " + error.what());
        }
        if (sweep.labels.size() != sweep.values.size()) {
            throw ContactSheetError("--sweep " + sweep.argument + ": one label per value is needed");
        }
        for (std::size_t v = 0; v < sweep.values.size(); ++v) {
            applyAndParse(*editor, {{&sweep, v}}, base_dir, source_name,
                          "--sweep " + sweep.argument + ": value " + sweep.labels[v]);
        }
    }

    ContactSheetPlan plan;
    plan.title = base.name;
    plan.sweeps = sweeps;
    const Sweep& column_sweep = sweeps.back();
    plan.columns = static_cast<int>(column_sweep.values.size());
    plan.rows = static_cast<int>(cell_count / column_sweep.values.size());
    for (const std::string& label : column_sweep.labels) plan.column_labels.push_back(column_sweep.field + " = " + label);

    // Cell k in row-major order: the first sweep varies slowest, the last (the columns) fastest.
    plan.cells.reserve(cell_count);
    for (std::size_t k = 0; k < cell_count; ++k) {
        ContactSheetCell cell;
        cell.row = static_cast<int>(k / column_sweep.values.size());
        cell.column = static_cast<int>(k % column_sweep.values.size());
        cell.value_indices.assign(sweeps.size(), 0);
        std::size_t rest = k;
        for (std::size_t s = sweeps.size(); s-- > 0;) {
            cell.value_indices[s] = rest % sweeps[s].values.size();
            rest /= sweeps[s].values.size();
        }
        std::vector<std::pair<const Sweep*, std::size_t>> settings;
        std::string combination;
        for (std::size_t s = 0; s < sweeps.size(); ++s) {
            settings.emplace_back(&sweeps[s], cell.value_indices[s]);
            combination += (combination.empty() ? "" : ", ") + sweeps[s].field + " = " + sweeps[s].labels[cell.value_indices[s]];
        }
        LoadedPreset loaded = applyAndParse(*editor, settings, base_dir, source_name, "the combination " + combination);
        cell.scene = std::move(loaded.scene);
        cell.resolved_objs = loaded.resolved();
        if (cell.column == 0 && sweeps.size() > 1) {
            std::vector<std::string> lines;
            for (std::size_t s = 0; s + 1 < sweeps.size(); ++s) {
                lines.push_back(sweeps[s].field + " = " + sweeps[s].labels[cell.value_indices[s]]);
            }
            plan.row_labels.push_back(std::move(lines));
        }
        plan.cells.push_back(std::move(cell));
    }
    return plan;
}

ContactSheetLayout layoutContactSheet(const ContactSheetPlan& plan, int cell_width, int cell_height, const Font& font,
                                      const ContactSheetStyle& style) {
    if (cell_width < 1 || cell_height < 1) {
        throw std::invalid_argument("contact sheet cells must be at least 1 x 1 pixels, got " +
                                    std::to_string(cell_width) + " x " + std::to_string(cell_height));
    }
    if (plan.rows < 1 || plan.columns < 1 ||
        plan.cells.size() != static_cast<std::size_t>(plan.rows) * static_cast<std::size_t>(plan.columns) ||
        plan.column_labels.size() != static_cast<std::size_t>(plan.columns)) {
        throw std::invalid_argument("layoutContactSheet: the plan's grid, cells and labels do not agree");
    }
    ContactSheetLayout layout;
    layout.cell_width = cell_width;
    layout.cell_height = cell_height;

    // Wider than an int can count is still "too large", so sizes are summed in 64 bits.
    using Wide = long long;
    const TextMetrics title = font.measureText(plan.title, style.title_pixel_height);
    const int label_line = font.measureText("", style.label_pixel_height).line_height;

    std::vector<int> column_widths, column_label_widths;
    for (const std::string& label : plan.column_labels) {
        const int width = font.measureText(label, style.label_pixel_height).width;
        column_label_widths.push_back(width);
        column_widths.push_back(std::max(cell_width, width + 2 * style.padding));
    }
    int row_label_width = 0;
    std::vector<int> row_heights(static_cast<std::size_t>(plan.rows), cell_height);
    for (std::size_t r = 0; r < plan.row_labels.size(); ++r) {
        for (const std::string& line : plan.row_labels[r]) {
            row_label_width = std::max(row_label_width, font.measureText(line, style.label_pixel_height).width);
        }
        const int text_height = static_cast<int>(plan.row_labels[r].size()) * label_line;
        if (r < row_heights.size()) row_heights[r] = std::max(cell_height, text_height + 2 * style.padding);
    }

    const int title_top = style.margin;
    const int header_top = title_top + title.line_height + 2 * style.padding;
    const int cells_top = header_top + label_line + style.padding;
    const int cells_left = style.margin + (row_label_width > 0 ? row_label_width + 2 * style.padding : 0);

    Wide grid_width = 0, grid_height = 0;
    for (const int w : column_widths) grid_width += w;
    for (const int h : row_heights) grid_height += h;
    grid_width += Wide{style.gap} * (plan.columns - 1);
    grid_height += Wide{style.gap} * (plan.rows - 1);
    const Wide width = std::max(Wide{cells_left} + grid_width + style.margin, Wide{2} * style.margin + title.width);
    const Wide height = Wide{cells_top} + grid_height + style.margin;
    if (width > kMaxContactSheetSide || height > kMaxContactSheetSide) {
        throw ContactSheetError("the contact sheet would be " + std::to_string(width) + " x " + std::to_string(height) +
                                " pixels (" + std::to_string(plan.rows) + " rows x " + std::to_string(plan.columns) +
                                " columns of " + std::to_string(cell_width) + " x " + std::to_string(cell_height) +
                                " cells), over the limit of " + std::to_string(kMaxContactSheetSide) +
                                " per side; use a smaller --size or fewer values");
    }
    layout.width = static_cast<int>(width);
    layout.height = static_cast<int>(height);
    layout.title = PixelRect{style.margin, title_top, title.width, title.line_height};

    std::vector<int> column_x, row_y;
    for (int c = 0, x = cells_left; c < plan.columns; ++c) {
        column_x.push_back(x);
        layout.column_headers.push_back(PixelRect{x + (column_widths[c] - column_label_widths[c]) / 2, header_top,
                                                  column_label_widths[c], label_line});
        x += column_widths[c] + style.gap;
    }
    for (int r = 0, y = cells_top; r < plan.rows; ++r) {
        row_y.push_back(y);
        if (!plan.row_labels.empty()) {
            const int text_height = static_cast<int>(plan.row_labels[r].size()) * label_line;
            layout.row_headers.push_back(PixelRect{style.margin, y + (row_heights[r] - text_height) / 2,
                                                   row_label_width, text_height});
        }
        y += row_heights[r] + style.gap;
    }
    for (const ContactSheetCell& cell : plan.cells) {
        const int x = column_x[cell.column] + (column_widths[cell.column] - cell_width) / 2;
        const int y = row_y[cell.row] + (row_heights[cell.row] - cell_height) / 2;
        layout.cells.push_back(PixelRect{x, y, cell_width, cell_height});
    }
    return layout;
}

Image renderContactSheet(const ContactSheetPlan& plan, const ContactSheetLayout& layout, const Font& font,
                         const ContactSheetCellRenderer& render_cell, const ContactSheetStyle& style) {
    if (layout.cells.size() != plan.cells.size() || layout.column_headers.size() != plan.column_labels.size() ||
        layout.row_headers.size() != plan.row_labels.size()) {
        throw std::invalid_argument("renderContactSheet: the layout was not made for this plan");
    }
    Image sheet;
    sheet.width = layout.width;
    sheet.height = layout.height;
    sheet.pixels.assign(static_cast<std::size_t>(sheet.width) * static_cast<std::size_t>(sheet.height),
                        glm::vec4(style.background, 1.0f));

    font.drawText(sheet, layout.title.x, layout.title.y, plan.title, style.title_pixel_height, style.text);
    for (std::size_t c = 0; c < plan.column_labels.size(); ++c) {
        font.drawText(sheet, layout.column_headers[c].x, layout.column_headers[c].y, plan.column_labels[c],
                      style.label_pixel_height, style.text);
    }
    for (std::size_t r = 0; r < plan.row_labels.size(); ++r) {
        int y = layout.row_headers[r].y;
        for (const std::string& line : plan.row_labels[r]) {
            y += font.drawText(sheet, layout.row_headers[r].x, y, line, style.label_pixel_height, style.text).line_height;
        }
    }

    for (std::size_t i = 0; i < plan.cells.size(); ++i) {
        const PixelRect& rect = layout.cells[i];
        const Image cell = render_cell(plan.cells[i], rect.width, rect.height);
        if (cell.width != rect.width || cell.height != rect.height ||
            cell.pixels.size() != static_cast<std::size_t>(rect.width) * static_cast<std::size_t>(rect.height)) {
            throw std::runtime_error("contact sheet cell " + std::to_string(i) + " rendered as " +
                                     std::to_string(cell.width) + " x " + std::to_string(cell.height) + ", expected " +
                                     std::to_string(rect.width) + " x " + std::to_string(rect.height));
        }
        for (int y = 0; y < rect.height; ++y) {
            std::copy_n(cell.pixels.begin() + static_cast<std::ptrdiff_t>(y) * rect.width, rect.width,
                        sheet.pixels.begin() + static_cast<std::ptrdiff_t>(rect.y + y) * sheet.width + rect.x);
        }
    }
    return sheet;
}

}  // namespace shadelab

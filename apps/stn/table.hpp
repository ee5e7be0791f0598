#pragma once
/// Plain-text tables with aligned columns, for the text output of every command.

#include <string>
#include <string_view>
#include <vector>

namespace stn_cli {

using Row = std::vector<std::string>;

/// Rows padded to aligned columns, each line indented by `indent` spaces; no trailing blanks.
[[nodiscard]] std::string format_table(const std::vector<Row>& rows, std::size_t indent = 0);

/// `text` with control characters shown as \xNN, so that names cannot drive the terminal.
[[nodiscard]] std::string printable(std::string_view text);

/// "1 arc", "3 arcs".
[[nodiscard]] std::string counted(std::size_t count, const std::string& noun);

}  // namespace stn_cli

#include "stn/apsp_writer.hpp"

#include "stn/json_writer.hpp"
#include "stn/pair_naming.hpp"
#include "stn/text_table.hpp"

namespace stn {

void write_apsp_json(Output& out, const Network& input, const DistanceMatrix& d) {
  const PairNaming naming(input);
  JsonNetworkWriter writer(out, input);
  for_each_pair_constraint(naming, d, [&](const Constraint& c, const Annotation* annotation) {
    writer.constraint(c, annotation);
  });
  writer.finish();
}

void write_apsp_table(Output& out, const Network& input, const DistanceMatrix& d) {
  const auto n = d.size();
  Table table(std::size_t{n} + 1, std::size_t{n} + 1);
  table.add("");
  for (TimepointId j = 0; j < n; ++j) table.add(input.timepoints.name(j));
  std::string cell;
  for (TimepointId i = 0; i < n; ++i) {
    table.add(input.timepoints.name(i));
    for (TimepointId j = 0; j < n; ++j) {
      const auto distance = d.at(i, j);
      cell.clear();
      distance ? append_ticks(cell, *distance, input.decimals) : void(cell = "inf");
      table.add(cell);
    }
  }
  out << table.text(0, Table::Widths::uniform);
}

}  // namespace stn

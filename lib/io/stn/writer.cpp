#include "stn/writer.hpp"

#include "stn/dimacs_writer.hpp"
#include "stn/graphml.hpp"
#include "stn/heatlab.hpp"
#include "stn/json_writer.hpp"
#include "stn/plain_text.hpp"
#include "stn/tpn.hpp"

namespace stn {
inline namespace STN_TICKS {

Dropped write_network(Output& out, const Network& network, FileFormat format) {
  switch (format) {
    case FileFormat::dimacs:
      write_dimacs(out, network);
      return dropped_annotations(network, {.name = true, .units = true});
    case FileFormat::plain:
      return write_plain_text(out, network);
    case FileFormat::graphml:
      return write_graphml(out, network);
    case FileFormat::heatlab:
      return write_heatlab(out, network);
    case FileFormat::tpn:
      return write_tpn(out, network);
    case FileFormat::json:
    case FileFormat::automatic:
    case FileFormat::rmpl:
      break;
  }
  write_json(out, network);
  return {};
}

}  // namespace STN_TICKS
}  // namespace stn

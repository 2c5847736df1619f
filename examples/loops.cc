// A stock Boost.Graph algorithm on a FOON read by the installed library: strong_components
// on the FOON's network (foon/core/network.h, a BGL graph over the FOON's own arrays) finds
// its loops, the objects that are needed, through the units that make them, to make
// themselves. A task tree that a robot cannot execute in any order leans on one of them.
//
//   loops FOON
//   loops ../shared/data/foon-assignment/FOON.txt
//
// For each strongly connected part with an object in it and more than one vertex, it
// prints a line "# loop N: O objects, U units", then its objects, one a line, as
// foon-retrieve names them ("pot (hot, contains water, in stove)").

#include <foon/core/foon.h>
#include <foon/formats/formats.h>
#include <foon/util/diagnostics.h>

#include <boost/graph/strong_components.hpp>
#include <iostream>
#include <map>
#include <string>
#include <vector>

namespace {

std::string describe(const foon::ObjectNode& object) {
  std::string text = object.label;
  for (std::size_t i = 0; i < object.states.size(); ++i) {
    const foon::State& state = object.states[i];
    text += i == 0 ? " (" : ", ";
    text += state.label;
    if (state.related_object) text += " " + *state.related_object;
    if (state.ingredients) {
      for (std::size_t k = 0; k < state.ingredients->size(); ++k)
        text += (k == 0 ? " " : ", ") + (*state.ingredients)[k];
    }
  }
  return object.states.empty() ? text : text + ")";
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::cerr << "usage: loops FOON\n";
    return 2;
  }
  const foon::ReadResult read = foon::read_file(argv[1], foon::ObjectModel::assignment);
  for (const auto& d : read.diagnostics) std::cerr << foon::format_diagnostic("loops", d) << "\n";
  if (foon::count_errors(read.diagnostics) > 0) return 3;

  const foon::Network network = read.foon.network();
  std::vector<std::size_t> component(num_vertices(network));
  boost::strong_components(network,
                           boost::make_iterator_property_map(component.begin(), get(boost::vertex_index, network)));

  // The vertices of each component, in vertex order: objects first, then motions.
  std::map<std::size_t, std::vector<foon::Network::vertex_descriptor>> members;
  for (auto [v, end] = vertices(network); v != end; ++v) members[component[*v]].push_back(*v);
  std::size_t loops = 0;
  for (const auto& [id, part] : members) {
    if (part.size() < 2) continue;
    std::size_t objects = 0;
    for (const auto v : part) objects += network[v].kind == foon::NodeKind::object ? 1 : 0;
    std::cout << "# loop " << ++loops << ": " << objects << " objects, " << part.size() - objects << " units\n";
    for (const auto v : part) {
      if (network[v].kind == foon::NodeKind::object) std::cout << describe(read.foon.object(network[v].index)) << "\n";
    }
  }
  return 0;
}

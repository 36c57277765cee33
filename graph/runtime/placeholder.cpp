namespace facet::graph {}

// (replaced as the host's commands land)
namespace facet::app {}

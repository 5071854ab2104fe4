#pragma once
// The chart the page draws, as GeoJSON in longitude/latitude (what OpenLayers reads): the world
// file's features (land, depth areas, shore constructions, aids, bridges, ...; docs/enc2sumo.md)
// and the SUMO net's lanes on top. Both are made once before the run, served as they are.
#include <string>

#include "core/geodesy.h"

namespace vw::web {

// Every feature of enc2sumo's NAME.world.json with its properties, coordinates turned from the
// net frame into degrees. Throws std::runtime_error naming the file when it cannot be read.
std::string world_geojson(const std::string& world_file, const core::NetGeoreference& geo);

// One LineString per lane of the net's normal edges (internal junction lanes left out), with
// the edge and lane ids. Throws std::runtime_error naming the file when it is not a SUMO net.
std::string net_geojson(const std::string& net_file, const core::NetGeoreference& geo);

// An empty FeatureCollection: a scenario without a world file or without a georeference.
std::string empty_geojson();

}  // namespace vw::web

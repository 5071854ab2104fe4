"""The grid convergence of a SUMO net: the grid bearing of true north at a net point, from the
net's own <location> (its projection and offset) through GDAL/OSR. SUMO's angles are grid
angles; a vessel's heading, course and the weather are true, so tests turn one into the other
by this. Found by a short step north, projected: exact enough for a test's 0.1°."""
import math

import sumolib
from osgeo import osr


def convergence_of_net(net_file):
    """γ(x_m, y_m) in degrees for the net in net_file: add it to a true bearing to get SUMO's."""
    location = sumolib.net.readNet(net_file)._location
    offset = [float(v) for v in location["netOffset"].split(",")]
    grid, geo = osr.SpatialReference(), osr.SpatialReference()
    grid.ImportFromProj4(location["projParameter"])
    geo.ImportFromEPSG(4326)
    for ref in (grid, geo):
        ref.SetAxisMappingStrategy(osr.OAMS_TRADITIONAL_GIS_ORDER)
    to_geo, to_grid = osr.CoordinateTransformation(grid, geo), osr.CoordinateTransformation(geo, grid)

    def convergence_deg(x_m, y_m):
        lon, lat, _ = to_geo.TransformPoint(x_m - offset[0], y_m - offset[1])
        nx, ny, _ = to_grid.TransformPoint(lon, lat + 1e-4)
        return math.degrees(math.atan2(nx + offset[0] - x_m, ny + offset[1] - y_m))
    return convergence_deg

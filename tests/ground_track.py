"""A truth position carried along its ground track for a moment: where an AIS report's fix
lies when its whole UTC second is not the step's time (a run that starts at a fraction of a
second). The report's position is the step's true position moved along its velocity over
ground to that second (src/ais/ais_system.cpp, fix_for); a few metres, so WGS-84 metres per
degree at the latitude are exact to a millimetre."""
import math


def moved_along_ground_track(lat_deg, lon_deg, sog_mps, cog_deg, dt_s):
    """(lat_deg, lon_deg) dt_s seconds on at sog_mps on the true course cog_deg."""
    lat = math.radians(lat_deg)
    m_per_deg_lat = 111132.954 - 559.822 * math.cos(2 * lat) + 1.175 * math.cos(4 * lat)
    m_per_deg_lon = 111412.84 * math.cos(lat) - 93.5 * math.cos(3 * lat)
    cog = math.radians(cog_deg)
    d_m = sog_mps * dt_s
    return lat_deg + d_m * math.cos(cog) / m_per_deg_lat, lon_deg + d_m * math.sin(cog) / m_per_deg_lon

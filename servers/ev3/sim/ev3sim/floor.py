# floor.py -- what a downward colour sensor sees on the delivery floor: dull terrain, dark roads, bright coloured tags.
#
# The sensor sees a small disc of floor (SPOT_RADIUS), so its reading
# changes smoothly across the edge of a road or a tag: it is the blend of
# the surfaces under the disc, approximated from the distance to the
# road's centre line and to the tag's centre. Readings carry a little
# noise from the world's seeded random source.

from ev3sim.roadmap import ROAD_HALF_WIDTH, TAG_RADIUS

SPOT_RADIUS = 6.0

TERRAIN_REFLECTANCE = 48.0
ROAD_REFLECTANCE = 6.0
TAG_REFLECTANCE = 88.0
NOISE = 1.0

# COL-COLOR codes of ev3dev: 1 black, 4 yellow, 7 brown
TERRAIN_COLOUR, ROAD_COLOUR, TAG_COLOUR = 7, 1, 4


def coverage(distance, half_width):
    """How much of the sensor's disc lies over a band or disc of this half width (0..1)."""
    return max(0.0, min(1.0, 0.5 - (distance - half_width) / (2.0 * SPOT_RADIUS)))


class Floor(object):
    def __init__(self, roadmap, random):
        self.roadmap = roadmap
        self.random = random

    def surfaces(self, p):
        """(how much road, how much tag) the sensor sees at point p."""
        road = coverage(self.roadmap.distance_to_road(p), ROAD_HALF_WIDTH)
        tag = coverage(self.roadmap.distance_to_tag(p)[0], TAG_RADIUS)
        return road, tag

    def reflectance(self, p):
        """Reflected light at p, 0..100, as an int."""
        road, tag = self.surfaces(p)
        value = TERRAIN_REFLECTANCE + (ROAD_REFLECTANCE - TERRAIN_REFLECTANCE) * road
        value += (TAG_REFLECTANCE - value) * tag
        value += self.random.gauss(0.0, NOISE)
        return int(round(max(0.0, min(100.0, value))))

    def colour(self, p):
        road, tag = self.surfaces(p)
        if tag >= 0.5:
            return TAG_COLOUR
        return ROAD_COLOUR if road >= 0.5 else TERRAIN_COLOUR

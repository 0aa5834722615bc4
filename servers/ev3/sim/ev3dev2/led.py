# ev3dev2.led (simulated) -- the brick's two status lights; their colours are kept for the display.

import ev3dev2


class Leds(object):
    COLORS = {'BLACK': (0, 0), 'RED': (1, 0), 'GREEN': (0, 1), 'AMBER': (1, 1),
              'ORANGE': (1, 0.5), 'YELLOW': (0.1, 1)}
    GROUPS = ('LEFT', 'RIGHT')

    def __init__(self):
        self._world = ev3dev2.world()
        self.colours = {'LEFT': 'GREEN', 'RIGHT': 'GREEN'}

    def set_color(self, group, color, pct=1):
        if group not in self.GROUPS:
            raise ValueError('%r is an invalid LED group, valid choices are LEFT, RIGHT' % group)
        if isinstance(color, str) and color not in self.COLORS:
            raise ValueError('%r is an invalid LED color, valid choices are %s'
                             % (color, ', '.join(sorted(self.COLORS))))
        self.colours[group] = color
        self._world.leds = dict(self.colours)

    def all_off(self):
        for group in self.GROUPS:
            self.set_color(group, 'BLACK')

    def reset(self):
        for group in self.GROUPS:
            self.set_color(group, 'GREEN')

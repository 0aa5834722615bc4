# customers.py -- the delivery service's packages and the customers who load and unload them.
#
# A package waits at its source until the robot calls there; the customer
# there puts it on board. It is taken off at its destination when the
# robot calls there. One call serves a location both ways, as the book's
# BAT has it: packages for this location come off, packages waiting here
# go on.

from collections import OrderedDict

WAITING, ON_BOARD, DELIVERED = 'waiting', 'on board', 'delivered'


class Package(object):
    def __init__(self, name, source, destination):
        self.name, self.source, self.destination = name, source, destination
        self.state = WAITING


class Customers(object):
    def __init__(self):
        self.packages = OrderedDict()

    def request(self, name, source, destination):
        """A customer at `source` has package `name` for `destination`."""
        if name in self.packages and self.packages[name].state != DELIVERED:
            raise ValueError('package %s is already %s' % (name, self.packages[name].state))
        self.packages[name] = Package(name, source, destination)

    def serve(self, location):
        """The customers at `location` answer the robot's call: (unloaded, loaded) names."""
        unloaded = [p.name for p in self.packages.values()
                    if p.state == ON_BOARD and p.destination == location]
        loaded = [p.name for p in self.packages.values()
                  if p.state == WAITING and p.source == location]
        for name in unloaded:
            self.packages[name].state = DELIVERED
        for name in loaded:
            self.packages[name].state = ON_BOARD
        return unloaded, loaded

    def work_at(self, location):
        """How many packages a call at `location` would move."""
        return sum(1 for p in self.packages.values()
                   if (p.state == ON_BOARD and p.destination == location)
                   or (p.state == WAITING and p.source == location))

    def all_delivered(self):
        return all(p.state == DELIVERED for p in self.packages.values())

    def on_board(self):
        return [p.name for p in self.packages.values() if p.state == ON_BOARD]

#!/usr/bin/env python3
# simulate.py -- runs an EV3 manager, unchanged, on the simulated delivery robot instead of a brick.
#
#   python3 servers/ev3/simulate.py [options] MANAGER.py [manager options]
#
# e.g.  python3 servers/ev3/simulate.py --show delivery_manager.py
#       python3 servers/ev3/simulate.py --show=map --speed 4 delivery_manager.py --port 8123
#
# The simulated ev3dev2 package (sim/ev3dev2) comes first on the import
# path, so the manager's `from ev3dev2.motor import ...` gets simulated
# devices on the simulated robot (sim/ev3sim). time.sleep runs on the
# simulation's clock, which --speed makes faster or slower than real time.
# The manager listens on 127.0.0.1 unless its own options say --host.

import argparse
import os
import runpy
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
SIM = os.path.join(HERE, 'sim')


def simulation_options(parser):
    """The options that shape the simulated robot and its world (shared with projects/delivery)."""
    parser.add_argument('--show', nargs='?', const='lines', choices=['lines', 'map'],
                        help='show the robot in the terminal: a line for each event (--show) '
                             'or a map redrawn in place (--show=map)')
    parser.add_argument('--speed', type=float, default=1.0,
                        help='how many times faster than real time the simulation runs '
                             '(default 1; 0: as fast as it can)')
    parser.add_argument('--seed', type=int, default=1, help='seed of the sensor noise')
    parser.add_argument('--customer-seconds', type=float, default=2.0,
                        help='how long a customer takes to answer a call (simulated seconds, '
                             'more for each package)')
    parser.add_argument('--wheel-error', type=float, default=0.01,
                        help='how far the real wheels differ from the manager\'s idea of them '
                             '(a fraction; default 0.01)')
    parser.add_argument('--track-error', type=float, default=-0.02,
                        help='the same for the distance between the wheels (default -0.02)')


def start_simulation(options):
    """Builds the simulated world, attaches it as the brick, and starts its display."""
    if SIM not in sys.path:
        sys.path.insert(0, SIM)
    if HERE not in sys.path:
        sys.path.insert(1, HERE)
    from ev3sim import brick
    from ev3sim.clock import VirtualClock
    from ev3sim.display import LineDisplay, MapDisplay
    from ev3sim.world import World
    clock = VirtualClock(speed=options.speed)
    world = World(clock, seed=options.seed, customer_seconds=options.customer_seconds,
                  wheel_error=options.wheel_error, track_error=options.track_error)
    brick.attach(world)
    brick.use_simulated_time(clock)
    if options.show == 'lines':
        LineDisplay(world)
    elif options.show == 'map':
        MapDisplay(world)
    return world


def run_manager(path, manager_args):
    """Runs the manager file as its own __main__, as `python3 path args` would."""
    if '--host' not in manager_args:
        manager_args = manager_args + ['--host', '127.0.0.1']
    sys.argv = [path] + manager_args
    runpy.run_path(path, run_name='__main__')


def main():
    parser = argparse.ArgumentParser(description='Runs an EV3 manager on the simulated delivery robot.')
    simulation_options(parser)
    parser.add_argument('manager', help='the manager program, e.g. delivery_manager.py')
    parser.add_argument('manager_args', nargs=argparse.REMAINDER, help='options for the manager')
    options = parser.parse_args()
    path = options.manager
    if not os.path.exists(path) and os.path.exists(os.path.join(HERE, path)):
        path = os.path.join(HERE, path)
    if not os.path.exists(path):
        parser.error('no manager program %s' % options.manager)
    start_simulation(options)
    run_manager(path, options.manager_args)


if __name__ == '__main__':
    main()

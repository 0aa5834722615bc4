# manager1.py -- the test manager of the book's Section 8.2 (Figures 8.5-8.7), on the ev3dev2 API.
#
# The ERGO side is the book's Projects/LEGO/test-manager1.scm:
#   endogenous (run_motor! t)   run the large motor on output port A for t
#                               milliseconds at speed 500 (degrees a second);
#                               the run goes on even if ERGO leaves meanwhile
#   endogenous req_sensor!      answered with (reply_sensor! n), n the colour
#                               sensor's reflected light, 0 (dark) to 100
# Needs a large motor on port A and a colour sensor on any input port.
#
#   python3 manager1.py [--port 8123] [--once]      on the brick
#   python3 simulate.py manager1.py                 on the simulated EV3
#
# Runs on the EV3 brick: Python 3.5, standard library and ev3dev2 only.

from ev3dev2.motor import LargeMotor, OUTPUT_A
from ev3dev2.sensor.lego import ColorSensor
from ev3dev2.sound import Sound

from ergo_communication import ergo_tcp_session, signal_exogenous
from ergo_manager import ActionError, command_line
from sexp import write_datum

MOTOR_SPEED = 500          # degrees a second, as in the book
LONGEST_RUN_MS = 60000     # a longer run is refused: it is surely a mistake

motor = LargeMotor(OUTPUT_A)
colour = ColorSensor()
colour.mode = 'COL-REFLECT'
sound = Sound()


def run_motor(ms):
    """Starts the motor for `ms` milliseconds and returns at once."""
    if isinstance(ms, bool) or not isinstance(ms, (int, float)) or not 0 <= ms <= LONGEST_RUN_MS:
        raise ActionError('run_motor! takes a time in milliseconds from 0 to %d, not %s'
                          % (LONGEST_RUN_MS, write_datum(ms)))
    motor.run_timed(time_sp=int(ms), speed_sp=MOTOR_SPEED)


def req_sensor():
    signal_exogenous('reply_sensor!', [colour.reflected_light_intensity])


def initialize():
    print('Starting Manager 1')
    sound.speak('Starting Manager One')


ACTIONS = {'run_motor!': run_motor, 'req_sensor!': req_sensor}


def main(argv=None):
    options = command_line('The test manager of the book\'s Section 8.2: '
                           'run_motor! and req_sensor!.', argv)
    ergo_tcp_session(options.port, initialize, ACTIONS, host=options.host,
                     once=options.once, name='manager1')


if __name__ == '__main__':
    main()

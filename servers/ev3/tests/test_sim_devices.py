# test_sim_devices.py -- the simulated ev3dev2 devices: ports, motors, speeds, sensors, sound and lights behave as the managers expect.
import math

import pytest


@pytest.fixture
def ev3(simulation):
    sim = simulation()
    import ev3dev2
    from ev3dev2 import motor, sound, led, button
    from ev3dev2.sensor import lego
    sim.ev3dev2, sim.motor, sim.lego, sim.sound, sim.led, sim.button = ev3dev2, motor, lego, sound, led, button
    return sim


def test_devices_are_found_on_their_ports_or_not_at_all(ev3):
    m, lego = ev3.motor, ev3.lego
    assert m.LargeMotor(m.OUTPUT_A).address == 'ev3-ports:outA'
    assert lego.ColorSensor().address == 'ev3-ports:in3'          # the only one: found without a port
    assert lego.TouchSensor('in1').address == 'ev3-ports:in1'
    with pytest.raises(ev3.ev3dev2.DeviceNotFound) as e:
        m.LargeMotor(m.OUTPUT_D)
    assert 'LargeMotor is not connected to ev3-ports:outD' in str(e.value)
    with pytest.raises(ev3.ev3dev2.DeviceNotFound):
        m.MediumMotor()                                            # the robot has none
    with pytest.raises(ev3.ev3dev2.DeviceNotFound):
        lego.TouchSensor('ev3-ports:in2')


def test_a_timed_run_turns_the_motor_by_speed_times_time(ev3):
    flag = ev3.motor.LargeMotor(ev3.motor.OUTPUT_A)
    flag.run_timed(time_sp=2000, speed_sp=500)
    assert flag.is_running
    ev3.clock.sleep(1.0)
    assert flag.position == 500
    ev3.clock.sleep(1.5)
    assert flag.position == 1000 and not flag.is_running
    assert [str(e) for e in ev3.world.events('motor')] == ['motor outA turned 1000 degrees']


def test_speeds_and_their_limits(ev3):
    m = ev3.motor
    flag = m.LargeMotor(m.OUTPUT_A)
    flag.on_for_seconds(m.SpeedDPS(360), 0.5)                     # blocks half a simulated second
    assert flag.position == 180
    flag.on_for_degrees(50, -90)                                  # 50% of 1050: back 90 degrees
    assert flag.position == 90
    flag.on_for_rotations(m.SpeedRPM(60), 1)
    assert flag.position == 450
    with pytest.raises(ValueError):
        m.SpeedPercent(120)
    with pytest.raises(ValueError):
        flag.on(m.SpeedDPS(2000))
    with pytest.raises(ValueError):
        flag.run_forever(speed_sp=5000)


def test_a_tank_drives_the_robot_forward_and_spins_it(ev3):
    tank = ev3.motor.MoveTank(ev3.motor.OUTPUT_B, ev3.motor.OUTPUT_C)
    x0 = ev3.world.snapshot()['x']
    tank.on_for_degrees(30, 30, 360)                              # one turn of a 56 mm wheel
    s = ev3.world.snapshot()
    assert s['x'] - x0 == pytest.approx(math.pi * 56.0, abs=0.5)
    assert s['heading'] == pytest.approx(0.0, abs=0.01)
    tank.on_for_degrees(-20, 20, 90 * 120 / 56.0)                 # a quarter turn on the spot
    assert ev3.world.snapshot()['heading'] == pytest.approx(90.0, abs=0.5)
    steer = ev3.motor.MoveSteering(ev3.motor.OUTPUT_B, ev3.motor.OUTPUT_C)
    left, right = steer.get_speed_steering(50, 40)
    assert (left.native_counts, right.native_counts) == (420.0, 0.0)


def test_the_colour_sensor_sees_the_road_ahead_and_rejects_unknown_modes(ev3):
    colour = ev3.lego.ColorSensor()
    colour.mode = 'COL-REFLECT'
    assert colour.reflected_light_intensity < 15                  # the road, 70 mm ahead of home
    assert colour.value() < 15
    assert colour.color_name == 'Black'
    with pytest.raises(ValueError):
        colour.mode = 'RGB-RAW'


def test_the_customer_answers_a_raised_flag_by_pressing_the_touch_sensor(ev3):
    touch = ev3.lego.TouchSensor()
    assert touch.wait_for_pressed(timeout_ms=500) is False       # nobody there yet
    ev3.world.request_delivery('pkg9', 1, 2)
    ev3.motor.LargeMotor(ev3.motor.OUTPUT_A).on_for_degrees(20, 90)
    start = ev3.clock.now()
    assert touch.wait_for_bump(timeout_ms=10000) is True
    assert ev3.clock.now() - start == pytest.approx(2 * 2.0 + 0.5, abs=0.05)   # 2 s, 2 more per package
    assert [str(e) for e in ev3.world.events('load')] == ['load pkg9 at 1']


def test_sounds_take_their_time_and_lights_check_their_colours(ev3):
    s = ev3.sound.Sound()
    start = ev3.clock.now()
    s.speak('Packages, please')
    assert ev3.clock.now() - start == pytest.approx(len('Packages, please') * 0.06)
    playing = s.beep(play_type=ev3.sound.Sound.PLAY_NO_WAIT_FOR_COMPLETE)
    assert playing.poll() is None
    playing.wait()
    assert [str(e) for e in ev3.world.events('sound')] == ['sound speech "Packages, please"', 'sound beep']
    leds = ev3.led.Leds()
    leds.set_color('LEFT', 'AMBER')
    assert ev3.world.leds['LEFT'] == 'AMBER'
    with pytest.raises(ValueError):
        leds.set_color('LEFT', 'PURPLE')
    assert ev3.button.Button().enter is False

# ev3dev2.sound (simulated) -- beeps, tones and speech: shown in the trace, taking their time, and heard by the customers.

import ev3dev2

SPEECH_SECONDS_PER_CHARACTER = 0.06


class Playback(object):
    """What a sound played without waiting returns: wait() waits for its end."""

    def __init__(self, clock, end):
        self.clock, self.end = clock, end

    def wait(self):
        left = self.end - self.clock.now()
        if left > 0:
            self.clock.sleep(left)
        return 0

    def poll(self):
        return 0 if self.clock.now() >= self.end else None


class Sound(object):
    PLAY_WAIT_FOR_COMPLETE, PLAY_NO_WAIT_FOR_COMPLETE, PLAY_LOOP = 0, 1, 2

    def __init__(self):
        self._world = ev3dev2.world()
        self._volume = 100

    def _play(self, description, seconds, play_type):
        if play_type not in (0, 1):
            raise ValueError('the simulated sound plays once, waiting (0) or not (1)')
        clock = self._world.clock
        self._world.sound(description, seconds)
        playback = Playback(clock, clock.now() + seconds)
        if play_type == self.PLAY_WAIT_FOR_COMPLETE:
            playback.wait()
            return None
        return playback

    def beep(self, args='', play_type=0):
        return self._play('beep', 0.1, play_type)

    def play_tone(self, frequency, duration, delay=0.0, volume=100, play_type=0):
        return self._play('tone %d Hz' % frequency, duration + delay, play_type)

    def tone(self, *args, **kwargs):
        return self._play('tones', 0.5, kwargs.get('play_type', 0))

    def speak(self, text, espeak_opts='-a 200 -s 130', volume=100, play_type=0):
        seconds = max(0.5, len(text) * SPEECH_SECONDS_PER_CHARACTER)
        return self._play('speech "%s"' % text, seconds, play_type)

    def set_volume(self, pct, channel=None):
        self._volume = pct

    def get_volume(self, channel=None):
        return self._volume

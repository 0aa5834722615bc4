// ScriptTests.cs — the CarChase scripts on the UnityEngine stand-in: what each does with a frame, a trigger, a key.
using UnityEngine;

public static class ScriptTests {
    // A JoyRide car with its server on a free port, awake and started.
    static JoyRideCar MakeJoyRide(out Rigidbody body) {
        GameObject.ClearScene();
        var car = new GameObject("JoyRide");
        body = car.AddComponent<Rigidbody>();
        JoyRideCar script = car.AddComponent<JoyRideCar>();
        script.port = 0;
        Life.Call(script, "Awake");
        Assert.Equal(60, Application.targetFrameRate, "the frame rate the book's per-frame amounts assume");
        Assert.Equal(0, QualitySettings.vSyncCount, "VSync off, without which Unity ignores the frame rate");
        script.server.log = message => { };
        Life.Call(script, "Start");
        return script;
    }

    [Check("JoyRideCar: go! pushes with 35, right-turn! turns 0.6 a frame, until stop! and straight!")]
    public static void JoyRideActions() {
        Rigidbody body;
        JoyRideCar car = MakeJoyRide(out body);
        try {
            Life.Call(car, "Update");
            Assert.Equal(0f, body.lastForce.z, "no force before any action");
            using (var ergo = new Loopback(car.server.Port)) {
                ergo.Send("go!\n");
                Assert.True(Loopback.WaitUntil(() => { Life.Call(car, "Update"); return body.lastForce.z != 0; }), "go! is taken");
                Assert.Equal(35f, body.lastForce.z, "forward force");
                Assert.Equal(0f, car.transform.lastRotation.y, "no turn yet");
                ergo.Send("right-turn!\n");
                Assert.True(Loopback.WaitUntil(() => { Life.Call(car, "Update"); return car.transform.lastRotation.y != 0; }), "right-turn! is taken");
                Assert.Equal(0.6f, car.transform.lastRotation.y, "a right turn");
                Life.Call(car, "Update");
                Assert.Equal(0.6f, car.transform.lastRotation.y, "it goes on turning the next frame");
                Assert.Equal(35f, body.lastForce.z, "and pushing");
                ergo.Send("fly!\nleft-turn!\nreverse!\n");
                Assert.True(Loopback.WaitUntil(() => { Life.Call(car, "Update"); return body.lastForce.z < 0; }), "reverse! is taken");
                Assert.Equal(-0.6f, car.transform.lastRotation.y, "left-turn! turns left");
                Assert.Equal(-35f, body.lastForce.z, "reverse! pushes back");
                Assert.True(Debug.logged.Contains("JoyRide: ignoring fly!"), "fly! is ignored and logged");
                ergo.Send("straight!\nstop!\n");
                Assert.True(Loopback.WaitUntil(() => { Life.Call(car, "Update"); return body.lastForce.z == 0; }), "stop! is taken");
                Assert.Equal(0f, car.transform.lastRotation.y, "straight! stops the turn");
            }
        } finally {
            Life.Call(car, "OnApplicationQuit");
        }
    }

    [Check("LookAheadScript: an object coming reports its distance from the car's front, going reports 0")]
    public static void LookAhead() {
        Rigidbody body;
        JoyRideCar car = MakeJoyRide(out body);
        try {
            var sensorObject = new GameObject("LookAhead");
            sensorObject.transform.parent = car.transform;
            sensorObject.transform.position = new Vector3(0, 0, 29);   // a box 50 long from z = 4
            sensorObject.transform.lossyScale = new Vector3(8, 1, 50);
            LookAheadScript sensor = sensorObject.AddComponent<LookAheadScript>();
            Life.Call(sensor, "Start");
            var rock = new GameObject("Rock");
            Collider c = rock.AddComponent<BoxCollider>();
            c.closestPoint = new Vector3(3, 0, 8);   // 5 from the car's front at z = 4
            using (var ergo = new Loopback(car.server.Port)) {
                Assert.True(Loopback.WaitUntil(() => car.server.connected), "ERGO is connected");
                Life.Call(sensor, "OnTriggerEnter", c);
                Assert.Equal("(object-detect! 5.0)", ergo.ReadLine(), "the rock at 5");
                Life.Call(sensor, "OnTriggerExit", c);
                Assert.Equal("(object-detect! 0)", ergo.ReadLine(), "the rock gone");
            }
        } finally {
            Life.Call(car, "OnApplicationQuit");
        }
    }

    [Check("BumperScript: the Patrol car's touch puts the light out and quits; a rock's does not")]
    public static void Bumper() {
        GameObject.ClearScene();
        var lightObject = new GameObject("OverheadLight");
        Light light = lightObject.AddComponent<Light>();
        light.intensity = 0.5f;
        var bumperObject = new GameObject("RearBumper");
        BumperScript bumper = bumperObject.AddComponent<BumperScript>();
        Life.Call(bumper, "Start");
        int quits = Application.quitRequests;
        Collider rock = new GameObject("Rock").AddComponent<BoxCollider>();
        Life.Call(bumper, "OnTriggerEnter", rock);
        Assert.Equal(quits, Application.quitRequests, "a rock does not end the game");
        Assert.Equal(0.5f, light.intensity, "the light stays on");
        Collider patrol = new GameObject("Patrol").AddComponent<BoxCollider>();
        Time.timeSinceLevelLoad = 23.456f;
        Life.Call(bumper, "OnTriggerEnter", patrol);
        Assert.Equal(quits + 1, Application.quitRequests, "the Patrol car ends the game");
        Assert.Equal(0f, light.intensity, "the light goes out");
        Assert.True(Debug.logged.Contains("JoyRide survived 23.46 s: caught by Patrol"), "the time is logged");
    }

    [Check("PatrolCar: the vertical axis pushes with 80, the horizontal turns 0.4")]
    public static void Patrol() {
        GameObject.ClearScene();
        var car = new GameObject("Patrol");
        Rigidbody body = car.AddComponent<Rigidbody>();
        PatrolCar script = car.AddComponent<PatrolCar>();
        Life.Call(script, "Start");
        Input.axes["Vertical"] = 1;
        Input.axes["Horizontal"] = -1;
        Life.Call(script, "Update");
        Assert.Equal(80f, body.lastForce.z, "up arrow: forward");
        Assert.Equal(-0.4f, car.transform.lastRotation.y, "left arrow: a left turn");
        Input.axes["Vertical"] = -1;
        Input.axes["Horizontal"] = 0;
        Life.Call(script, "Update");
        Assert.Equal(-80f, body.lastForce.z, "down arrow: backward");
        Assert.Equal(0f, car.transform.lastRotation.y, "no turn");
        Input.axes.Clear();
    }
}

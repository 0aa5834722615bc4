// SceneHost.cs — the JoyRide car's Unity scripts run headless on the UnityEngine stand-in, for an ERGO driver to drive.
using System;
using System.Diagnostics;
using System.Threading;
using UnityEngine;

// Builds the JoyRide car as the scene of ../README.md has it (the car, its
// LookAhead child), with its ErgoServer on PORT (8123 by default), and runs
// the frames at 60 a second, as Unity would, for an ERGO driver connected to
// it. A rock is scripted to come and go before the look-ahead sensor: once
// the car has been told go!, the rock comes 30 ahead of its front; once it
// turns, the rock goes. When the car has gone straight again the game quits
// (status 0), and at SECONDS (default 30) without that, status 1. Each
// action that changes the car is printed with what the car then does:
//   JoyRide go!: force 35, turn 0
public static class SceneHost {
    public static int Main(string[] args) {
        int port = args.Length > 0 ? int.Parse(args[0]) : ErgoServer.DefaultPort;
        double seconds = args.Length > 1 ? double.Parse(args[1]) : 30;

        var car = new GameObject("JoyRide");
        Rigidbody body = car.AddComponent<Rigidbody>();
        JoyRideCar joyride = car.AddComponent<JoyRideCar>();
        joyride.port = port;
        var sensorObject = new GameObject("LookAhead");
        sensorObject.transform.parent = car.transform;
        sensorObject.transform.position = new Vector3(0, 0, 29);   // 50 long, from the front at z = 4
        sensorObject.transform.lossyScale = new Vector3(8, 1, 50);
        LookAheadScript sensor = sensorObject.AddComponent<LookAheadScript>();
        Collider rock = new GameObject("Rock").AddComponent<BoxCollider>();
        rock.closestPoint = new Vector3(0, 0, 34);                  // 30 ahead of the front

        Life.Call(joyride, "Awake");
        joyride.server.log = message => Console.Error.WriteLine(message);
        Life.Call(joyride, "Start");
        Life.Call(sensor, "Start");

        int stage = 0;   // 0: waiting for go!; 1: the rock ahead; 2: the rock gone
        string before = "";
        var clock = Stopwatch.StartNew();
        for (long frame = 0; clock.Elapsed.TotalSeconds < seconds; frame++) {
            Life.Call(joyride, "Update");
            string act = joyride.server.hasData ? joyride.server.getEndogenous() : null;
            string now = "force " + body.lastForce.z + ", turn " + car.transform.lastRotation.y;
            if (act != null && now != before) Console.WriteLine("JoyRide " + act + ": " + now);
            before = now;
            if (stage == 0 && body.lastForce.z > 0) {
                Life.Call(sensor, "OnTriggerEnter", rock);
                stage = 1;
            } else if (stage == 1 && car.transform.lastRotation.y != 0) {
                Life.Call(sensor, "OnTriggerExit", rock);
                stage = 2;
            } else if (stage == 2 && car.transform.lastRotation.y == 0) {
                Console.WriteLine("the game quits");
                Life.Call(joyride, "OnApplicationQuit");
                return 0;
            }
            long due = (frame + 1) * 1000 / Application.targetFrameRate;
            long wait = due - clock.ElapsedMilliseconds;
            if (wait > 0) Thread.Sleep((int)wait);
        }
        Console.WriteLine("no driver took the car round the rock in " + seconds + " s");
        Life.Call(joyride, "OnApplicationQuit");
        return 1;
    }
}

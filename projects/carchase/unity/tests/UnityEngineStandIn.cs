// UnityEngineStandIn.cs — a stand-in for the few UnityEngine types the CarChase scripts use, to compile and test them with Mono.
//
// This is not Unity: it has only the members the scripts in ../Assets call,
// with the same names and signatures, and it records what the scripts do
// (forces, turns, log lines, quitting) so that the tests can look. Nothing
// moves by itself: there is no physics and no frame loop; a test calls a
// script's Awake, Start, Update and trigger methods itself.
using System;
using System.Collections.Generic;

namespace UnityEngine {

public struct Vector3 {
    public float x, y, z;
    public Vector3(float x, float y, float z) { this.x = x; this.y = y; this.z = z; }
    public static Vector3 zero { get { return new Vector3(0, 0, 0); } }
    public static Vector3 operator +(Vector3 a, Vector3 b) { return new Vector3(a.x + b.x, a.y + b.y, a.z + b.z); }
    public static Vector3 operator -(Vector3 a, Vector3 b) { return new Vector3(a.x - b.x, a.y - b.y, a.z - b.z); }
    public static float Distance(Vector3 a, Vector3 b) {
        Vector3 d = a - b;
        return (float)Math.Sqrt(d.x * d.x + d.y * d.y + d.z * d.z);
    }
    public override string ToString() { return "(" + x + ", " + y + ", " + z + ")"; }
}

public class Object {
    public string name = "";
}

public class Component : Object {
    public GameObject gameObject;
    public Transform transform { get { return gameObject.transform; } }
    public T GetComponent<T>() where T : Component { return gameObject.GetComponent<T>(); }
}

public class Behaviour : Component {
    public bool enabled = true;
}

public class MonoBehaviour : Behaviour {}

// Rotate adds to eulerAngles; the last turn is kept for the tests.
// `forward` and `lossyScale` are what a test sets (no rotation is computed).
public class Transform : Component {
    public Vector3 position;
    public Vector3 forward = new Vector3(0, 0, 1);
    public Vector3 lossyScale = new Vector3(1, 1, 1);
    public Vector3 eulerAngles;
    public Transform parent;
    public Vector3 lastRotation;
    public void Rotate(float x, float y, float z) {
        lastRotation = new Vector3(x, y, z);
        eulerAngles = eulerAngles + lastRotation;
    }
}

// AddRelativeForce records the force of the frame.
public class Rigidbody : Component {
    public Vector3 lastForce;
    public int forces;
    public void AddRelativeForce(float x, float y, float z) {
        lastForce = new Vector3(x, y, z);
        forces++;
    }
}

// The point a test says is the closest of the collider's bounds.
public class Collider : Component {
    public Vector3 closestPoint;
    public Vector3 ClosestPointOnBounds(Vector3 position) { return closestPoint; }
}

public class BoxCollider : Collider {}

public class Light : Behaviour {
    public float intensity = 1;
}

public class GameObject : Object {
    private static readonly List<GameObject> scene = new List<GameObject>();
    private readonly List<Component> components = new List<Component>();
    public Transform transform;

    public GameObject(string name) {
        this.name = name;
        transform = AddComponent<Transform>();
        scene.Add(this);
    }

    public T AddComponent<T>() where T : Component, new() {
        T c = new T();
        c.gameObject = this;
        c.name = name;
        components.Add(c);
        return c;
    }

    public T GetComponent<T>() where T : Component {
        foreach (Component c in components)
            if (c is T) return (T)c;
        return null;
    }

    public static GameObject Find(string name) {
        foreach (GameObject g in scene)
            if (g.name == name) return g;
        return null;
    }

    // Forgets every object (between tests).
    public static void ClearScene() { scene.Clear(); }
}

public static class Application {
    public static int targetFrameRate = -1;
    public static int quitRequests;
    public static void Quit() { quitRequests++; }
}

public static class QualitySettings {
    public static int vSyncCount = 1;
}

// The axes a test sets stand for the keys held.
public static class Input {
    public static readonly Dictionary<string, float> axes = new Dictionary<string, float>();
    public static float GetAxis(string axisName) {
        float v;
        return axes.TryGetValue(axisName, out v) ? v : 0f;
    }
}

public static class Debug {
    public static readonly List<string> logged = new List<string>();
    public static void Log(object message) {
        lock (logged) logged.Add(message == null ? "null" : message.ToString());
    }
}

public static class Time {
    public static float timeSinceLevelLoad;
}

}  // namespace UnityEngine

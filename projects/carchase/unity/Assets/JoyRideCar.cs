// JoyRideCar.cs — the JoyRide car, driven by an ERGO program through an ErgoServer (Figure 9.6).
using UnityEngine;

// Attach to the car "JoyRide" (with a Rigidbody). Each frame it takes at
// most one endogenous action from ERGO and keeps turning and pushing as the
// last actions said: right-turn!, left-turn! and straight! set the turn (0.6
// degrees a frame), go!, stop! and reverse! the force (35 forward or back).
// Other actions are ignored. The LookAhead sensor shares its server.
public class JoyRideCar : MonoBehaviour {
    public float forwardSpeed = 35f;
    public float turnSpeed = 0.6f;
    public int port = ErgoServer.DefaultPort;

    public ErgoServer server;

    private Rigidbody body;
    private Transform car;
    private int turnDir = 0;      // 1 right, -1 left, 0 straight
    private int forwardDir = 0;   // 1 forward, -1 backward, 0 no force

    void Awake() {
        // The book's amounts are per frame; carchase-server runs 60 frames a
        // second. (Unity ignores targetFrameRate while VSync is on.)
        QualitySettings.vSyncCount = 0;
        Application.targetFrameRate = 60;
        // Made here, before any Start, so that the LookAhead finds it.
        server = new ErgoServer(port);
    }

    void Start() {
        body = GetComponent<Rigidbody>();
        car = GetComponent<Transform>();
        server.Start();
    }

    void OnApplicationQuit() {
        server.Stop();
    }

    void Update() {
        server.Update();
        if (server.hasData) Perform(server.getEndogenous());
        car.Rotate(0, turnDir * turnSpeed, 0);
        body.AddRelativeForce(0, 0, forwardDir * forwardSpeed);
    }

    private void Perform(string act) {
        switch (act) {
            case "right-turn!": turnDir = 1; break;
            case "left-turn!": turnDir = -1; break;
            case "straight!": turnDir = 0; break;
            case "go!": forwardDir = 1; break;
            case "stop!": forwardDir = 0; break;
            case "reverse!": forwardDir = -1; break;
            default: Debug.Log("JoyRide: ignoring " + act); break;
        }
    }
}

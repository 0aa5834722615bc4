// LookAheadScript.cs — the JoyRide car's look-ahead sensor: reports what comes in front of it (Figure 9.8).
using UnityEngine;

// Attach to "LookAhead", an invisible trigger box (IsTrigger checked, no
// MeshRenderer) that is a child of the JoyRide car and starts at its front.
// When something comes to touch the box, ERGO is sent (object-detect! D),
// D the distance from the look-ahead point to the closest point of the
// thing's bounds; when the thing no longer touches it, (object-detect! 0).
// The look-ahead point is the middle of the box's near face, the car's
// front, as in carchase-server (the book's script measures from the box's
// centre instead).
public class LookAheadScript : MonoBehaviour {
    private ErgoServer server;
    private Transform sensor;

    void Start() {
        sensor = transform;
        server = transform.parent.GetComponent<JoyRideCar>().server;
    }

    // The middle of the face of the box nearest the car.
    Vector3 LookAheadPoint() {
        Vector3 f = sensor.forward;
        float half = sensor.lossyScale.z / 2;
        return sensor.position - new Vector3(f.x * half, f.y * half, f.z * half);
    }

    void OnTriggerEnter(Collider other) {
        Vector3 here = LookAheadPoint();
        Vector3 nearest = other.ClosestPointOnBounds(here);
        server.signalExogenous(ErgoProtocol.ObjectDetected(Vector3.Distance(here, nearest)));
    }

    void OnTriggerExit(Collider other) {
        server.signalExogenous(ErgoProtocol.ObjectGone);
    }
}

// PatrolCar.cs — the Patrol car, driven with the arrow keys (Figure 9.2).
using UnityEngine;

// Attach to the car "Patrol" (with a Rigidbody, and the Main Camera inside
// it). Each frame the vertical axis (up and down arrows) pushes it forward
// or back with a force of 80, and the horizontal axis (right and left)
// turns it 0.4 degrees.
public class PatrolCar : MonoBehaviour {
    public float forwardSpeed = 80f;
    public float turnSpeed = 0.4f;

    private Rigidbody body;
    private Transform car;

    void Start() {
        body = GetComponent<Rigidbody>();
        car = GetComponent<Transform>();
    }

    void Update() {
        float forward = Input.GetAxis("Vertical") * forwardSpeed;
        float turn = Input.GetAxis("Horizontal") * turnSpeed;
        car.Rotate(0, turn, 0);
        body.AddRelativeForce(0, 0, forward);
    }
}

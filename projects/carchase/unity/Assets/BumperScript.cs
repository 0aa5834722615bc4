// BumperScript.cs — the JoyRide car's rear bumper: the game ends when the Patrol car touches it (Figure 9.7).
using UnityEngine;

// Attach to "RearBumper", an invisible trigger box (IsTrigger checked, no
// MeshRenderer) that is a child of the JoyRide car at its rear. When the
// car named `catcher` touches it, the overhead light goes out, the time the
// JoyRide car survived is logged and the game quits. (The book's script
// ends the game on any touch; a rock touched while backing does not here.)
public class BumperScript : MonoBehaviour {
    public string catcher = "Patrol";
    public string lightName = "OverheadLight";

    private Light overhead;

    void Start() {
        GameObject light = GameObject.Find(lightName);
        if (light != null) overhead = light.GetComponent<Light>();
    }

    void OnTriggerEnter(Collider other) {
        if (other.gameObject.name != catcher) return;
        if (overhead != null) overhead.intensity = 0.0f;
        Debug.Log("JoyRide survived " + Time.timeSinceLevelLoad.ToString("0.00") + " s: caught by " + catcher);
        Application.Quit();
    }
}

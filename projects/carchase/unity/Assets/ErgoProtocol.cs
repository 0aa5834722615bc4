// ErgoProtocol.cs — the lines between ERGO and the JoyRide car: framing, commands, reports.
using System;
using System.Collections.Generic;
using System.Globalization;
using System.Text;

// Cuts the bytes a driver sends into lines ('\n', with a '\r' before it
// dropped). A line that is longer than maxLine, or that holds a control
// character other than a tab, is not a line of an ERGO driver: the framer
// then reports garbage and keeps nothing more. Invariant: pending holds the
// bytes of the current line, never more than maxLine.
public class ErgoLineFramer {
    public const int DefaultMaxLine = 65536;

    private readonly int maxLine;
    private readonly List<byte> pending = new List<byte>();

    public ErgoLineFramer(int maxLine = DefaultMaxLine) {
        this.maxLine = maxLine;
    }

    // Why the stream is garbage, or null while it is not.
    public string Garbage { get; private set; }

    // Adds count bytes of data; returns the lines they complete (those
    // before the garbage, if it comes).
    public List<string> Feed(byte[] data, int count) {
        var lines = new List<string>();
        for (int i = 0; i < count && Garbage == null; i++) {
            byte b = data[i];
            if (b == (byte)'\n') {
                string line = Take();
                Garbage = ErgoProtocol.WhyGarbage(line);
                if (Garbage == null) lines.Add(line);
            } else if (pending.Count >= maxLine) {
                Garbage = "a line longer than " + maxLine + " bytes";
            } else {
                pending.Add(b);
            }
        }
        return lines;
    }

    // At the end of the stream: the last line if it had no newline, or null.
    public string Finish() {
        if (pending.Count == 0 || Garbage != null) return null;
        string line = Take();
        string why = ErgoProtocol.WhyGarbage(line);
        if (why != null) {
            Garbage = why;
            return null;
        }
        return line;
    }

    private string Take() {
        int n = pending.Count;
        if (n > 0 && pending[n - 1] == (byte)'\r') n--;
        string line = Encoding.UTF8.GetString(pending.ToArray(), 0, n);
        pending.Clear();
        return line;
    }
}

// The JoyRide car's protocol, as the headless game (carchase-server) speaks
// it too: tests/carchase/protocol-cases.txt holds both to the same answers.
public static class ErgoProtocol {
    // The endogenous actions the JoyRide car performs, bare symbols.
    public static readonly string[] Commands = {
        "right-turn!", "left-turn!", "straight!", "go!", "stop!", "reverse!"
    };

    // Why a line is not text (a control character other than a tab), or null.
    public static string WhyGarbage(string line) {
        foreach (char c in line) {
            if ((c < ' ' && c != '\t') || c == '\x7f')
                return "a control character (code " + (int)c + ")";
        }
        return null;
    }

    // The action a line holds, without the spaces and tabs round it: null
    // for a blank line or a comment (from ';').
    public static string ActionOf(string line) {
        int semicolon = line.IndexOf(';');
        if (semicolon >= 0) line = line.Substring(0, semicolon);
        line = line.Trim(' ', '\t');
        return line.Length == 0 ? null : line;
    }

    // Whether an action is one of the car's commands.
    public static bool IsCommand(string action) {
        return Array.IndexOf(Commands, action) >= 0;
    }

    // A report is never below this, so that a touching object is not taken
    // for the 0 that means "clear".
    public const double MinReport = 0.01;

    // The look-ahead sensor's report of an object at a distance, rounded to
    // hundredths (halves away from zero; at least MinReport) and written with
    // a decimal point whatever the machine's culture: (object-detect! 12.35).
    public static string ObjectDetected(double distance) {
        double rounded = Math.Max(MinReport, Math.Round(distance, 2, MidpointRounding.AwayFromZero));
        return "(object-detect! " + rounded.ToString("0.0#", CultureInfo.InvariantCulture) + ")";
    }

    // The report that nothing is ahead any more.
    public const string ObjectGone = "(object-detect! 0)";

    // The line a second program is sent before it is closed, while the
    // driver numbered `driver` (connected from `peer`, "127.0.0.1:40312")
    // drives.
    public static string Refusal(int driver, string peer) {
        return "(refused \"driver " + driver + " (" + peer + ") is driving\")";
    }
}

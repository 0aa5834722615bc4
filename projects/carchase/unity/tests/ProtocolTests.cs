// ProtocolTests.cs — line framing, commands and reports of the ErgoServer protocol.
using System.Collections.Generic;
using System.Globalization;
using System.Text;
using System.Threading;

public static class ProtocolTests {
    static List<string> Feed(ErgoLineFramer f, string text) {
        byte[] b = Encoding.UTF8.GetBytes(text);
        return f.Feed(b, b.Length);
    }

    [Check("framing: lines cut anywhere are put together; CR LF counts as a newline")]
    public static void Framing() {
        var f = new ErgoLineFramer();
        Assert.Equal(0, Feed(f, "go").Count, "half a line is no line");
        List<string> lines = Feed(f, "!\r\nright-tu");
        Assert.Equal(1, lines.Count, "one line completed");
        Assert.Equal("go!", lines[0], "the first line, without CR");
        lines = Feed(f, "rn!\n\nstop!\n");
        Assert.Equal(3, lines.Count, "three more lines, one of them empty");
        Assert.Equal("right-turn!", lines[0], "the line cut in two");
        Assert.Equal("", lines[1], "the empty line");
        Assert.Equal(null, f.Garbage, "text is not garbage");
    }

    [Check("framing: the last line without a newline is taken at the end")]
    public static void LastLine() {
        var f = new ErgoLineFramer();
        Feed(f, "go!\nstop!");
        Assert.Equal("stop!", f.Finish(), "the unfinished line");
        Assert.Equal(null, f.Finish(), "nothing after it");
    }

    [Check("framing: a line over the limit is garbage, and nothing after it is taken")]
    public static void Overlong() {
        var f = new ErgoLineFramer(16);
        Assert.Equal(1, Feed(f, "go!\n").Count, "a short line");
        Assert.Equal(0, Feed(f, new string('x', 40) + "\nstop!\n").Count, "no lines after the long one");
        Assert.True(f.Garbage != null && f.Garbage.Contains("longer than 16"), "the framer says why: " + f.Garbage);
    }

    [Check("framing: a control character makes the line garbage")]
    public static void ControlCharacters() {
        var f = new ErgoLineFramer();
        List<string> lines = Feed(f, "go!\nstop!\u0001\u0002\nright-turn!\n");
        Assert.Equal(1, lines.Count, "only the line before the garbage is taken");
        Assert.Equal("go!", lines[0], "the line before");
        Assert.True(f.Garbage != null && f.Garbage.Contains("code 1"), "the framer says why: " + f.Garbage);
        var tabs = new ErgoLineFramer();
        Assert.Equal(1, Feed(tabs, "\tgo!\t\n").Count, "tabs are allowed");
    }

    [Check("commands: spaces and comments are taken off; blank lines are no action")]
    public static void Commands() {
        Assert.Equal("go!", ErgoProtocol.ActionOf("  go!  "), "spaces round an action");
        Assert.Equal("stop!", ErgoProtocol.ActionOf("stop! ; brake"), "a comment after an action");
        Assert.Equal(null, ErgoProtocol.ActionOf("   "), "a blank line");
        Assert.Equal(null, ErgoProtocol.ActionOf("; a comment"), "a comment line");
        foreach (string c in new[] { "right-turn!", "left-turn!", "straight!", "go!", "stop!", "reverse!" })
            Assert.True(ErgoProtocol.IsCommand(c), c + " is a command");
        Assert.True(!ErgoProtocol.IsCommand("(go!)"), "(go!) is not a command");
        Assert.True(!ErgoProtocol.IsCommand("fly!"), "fly! is not a command");
    }

    [Check("reports: (object-detect! D) to hundredths, never 0 for an object, a point in every culture")]
    public static void Reports() {
        Assert.Equal("(object-detect! 12.35)", ErgoProtocol.ObjectDetected(12.3456), "rounded to hundredths");
        Assert.Equal("(object-detect! 48.0)", ErgoProtocol.ObjectDetected(48), "a whole number, written inexact");
        Assert.Equal("(object-detect! 0.01)", ErgoProtocol.ObjectDetected(0.0001), "an object touching the sensor");
        Assert.Equal("(object-detect! 0)", ErgoProtocol.ObjectGone, "nothing ahead");
        CultureInfo saved = Thread.CurrentThread.CurrentCulture;
        try {
            Thread.CurrentThread.CurrentCulture = new CultureInfo("de-DE");
            Assert.Equal("(object-detect! 7.5)", ErgoProtocol.ObjectDetected(7.5), "in a culture with a decimal comma");
        } finally {
            Thread.CurrentThread.CurrentCulture = saved;
        }
    }
}

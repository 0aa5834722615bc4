// ProtocolCases.cs — the protocol cases both games must pass (tests/carchase/protocol-cases.txt), run on ErgoProtocol.
using System;
using System.Collections.Generic;
using System.Globalization;
using System.IO;
using System.Text;

// Reads the case file named by CARCHASE_PROTOCOL_CASES (unity-scripts.sh
// sets it) and checks each case: what the ErgoServer takes from a driver's
// bytes (the framer, then ActionOf, as ReadLoop and Update hand lines on to
// the JoyRide car, which performs the commands and ignores the rest), the
// look-ahead sensor's reports and a refusal. The file's header says its format.
public static class ProtocolCaseTests {
    // A token of a case line: a word, or the bytes of a quoted chunk.
    class Token {
        public string Word;
        public byte[] Bytes;
    }

    static List<Token> Tokens(string line) {
        var tokens = new List<Token>();
        int i = 0;
        while (i < line.Length) {
            if (line[i] == ' ' || line[i] == '\t') { i++; continue; }
            if (line[i] != '"') {
                int start = i;
                while (i < line.Length && line[i] != ' ' && line[i] != '\t') i++;
                tokens.Add(new Token { Word = line.Substring(start, i - start) });
                continue;
            }
            var bytes = new List<byte>();
            for (i++; ; i++) {
                if (i >= line.Length) throw new CheckFailed("an unfinished string in: " + line);
                char c = line[i];
                if (c == '"') { i++; break; }
                if (c != '\\') {
                    bytes.AddRange(Encoding.UTF8.GetBytes(c.ToString()));
                    continue;
                }
                char e = line[++i];
                switch (e) {
                    case 'n': bytes.Add((byte)'\n'); break;
                    case 'r': bytes.Add((byte)'\r'); break;
                    case 't': bytes.Add((byte)'\t'); break;
                    case '\\': bytes.Add((byte)'\\'); break;
                    case '"': bytes.Add((byte)'"'); break;
                    case 'x':
                        bytes.Add(byte.Parse(line.Substring(i + 1, 2), NumberStyles.HexNumber));
                        i += 2;
                        break;
                    default: throw new CheckFailed("an unknown escape \\" + e + " in: " + line);
                }
            }
            int times = 1;
            if (i < line.Length && line[i] == '*') {
                int start = ++i;
                while (i < line.Length && char.IsDigit(line[i])) i++;
                times = int.Parse(line.Substring(start, i - start));
            }
            var all = new List<byte>();
            for (int k = 0; k < times; k++) all.AddRange(bytes);
            tokens.Add(new Token { Bytes = all.ToArray() });
        }
        return tokens;
    }

    // What the game takes from the chunks a driver sends before it closes.
    static List<string> Taken(List<byte[]> chunks) {
        var framer = new ErgoLineFramer();
        var taken = new List<string>();
        Action<string> take = line => {
            string act = ErgoProtocol.ActionOf(line);
            if (act != null) taken.Add(ErgoProtocol.IsCommand(act) ? act : "ignored");
        };
        foreach (byte[] chunk in chunks) {
            foreach (string line in framer.Feed(chunk, chunk.Length)) take(line);
            if (framer.Garbage != null) break;
        }
        if (framer.Garbage == null) {
            string last = framer.Finish();
            if (last != null) take(last);
        }
        if (framer.Garbage != null) taken.Add("garbage");
        return taken;
    }

    static string Report(List<Token> t, string line) {
        if (t[0].Word == "gone" && t.Count == 3) return ErgoProtocol.ObjectGone;
        if (t[0].Word == "refused" && t.Count == 5) return ErgoProtocol.Refusal(int.Parse(t[1].Word), t[2].Word);
        if (t[0].Word == "object" && t.Count == 4)
            return ErgoProtocol.ObjectDetected(double.Parse(t[1].Word, CultureInfo.InvariantCulture));
        throw new CheckFailed("not a case: " + line);
    }

    [Check("protocol cases: the lines taken and the reports, as carchase-server gives them")]
    public static void Cases() {
        string path = Environment.GetEnvironmentVariable("CARCHASE_PROTOCOL_CASES");
        Assert.True(path != null, "CARCHASE_PROTOCOL_CASES names the case file");
        int cases = 0;
        foreach (string line in File.ReadAllLines(path)) {
            if (line.Trim().Length == 0 || line.StartsWith("#")) continue;
            List<Token> t = Tokens(line);
            int arrow = t.FindIndex(x => x.Word == "=>");
            Assert.True(arrow > 0, "a case has =>: " + line);
            if (t[0].Word == "send") {
                var chunks = new List<byte[]>();
                for (int i = 1; i < arrow; i++) chunks.Add(t[i].Bytes);
                var expected = new List<string>();
                for (int i = arrow + 1; i < t.Count; i++) expected.Add(t[i].Word);
                Assert.Equal(string.Join(" ", expected), string.Join(" ", Taken(chunks)), line);
            } else {
                Assert.True(arrow == t.Count - 2 && t[arrow + 1].Bytes != null, "one report after =>: " + line);
                Assert.Equal(Encoding.UTF8.GetString(t[arrow + 1].Bytes), Report(t, line), line);
            }
            cases++;
        }
        Assert.True(cases >= 20, "the file has its cases (" + cases + ")");
    }
}

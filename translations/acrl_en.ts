<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="en_US">
<context>
    <name>ArmOverlay</name>
    <message>
        <source>step %1 / %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>step %1</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>MyoError</name>
    <message>
        <source>No error.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>This computer has no Bluetooth adapter.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Bluetooth is switched off. Switch it on and try again.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The Bluetooth adapter could not scan.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>This program may not use Bluetooth (permission denied).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>No Myo armband found. Is it charged and near?</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The armband refused the connection.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Connecting to the armband took too long.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The device does not offer the Myo&apos;s services.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The armband did not confirm a command.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The link to the armband was lost.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Unknown Bluetooth error.</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>QObject</name>
    <message>
        <source>ACRL Studio</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cannot use the parameters file %1:
%2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cannot open the study database:
%1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Interrupted runs</source>
        <translation type="unfinished"></translation>
    </message>
    <message numerus="yes">
        <source>%n run(s) ended without being closed (the application stopped during them). They are marked interrupted; their steps up to the last second are kept.</source>
        <translation type="unfinished">
            <numerusform></numerusform>
            <numerusform></numerusform>
        </translation>
    </message>
</context>
<context>
    <name>StudioOptions</name>
    <message>
        <source>Interactive actor-critic RL user studies: a learning robot arm, live plots, and the participant&apos;s EMG control and REWARD/PUNISH feedback.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Study database file.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Condition to preselect: C, CF, F, simCF, simC.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>EMG source: simulated, myo or file:PATH.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Language: en, fr or de.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Seed of the first session.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Parameters file (key=value or JSON).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Open the participant&apos;s window.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Start the preselected session at once.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Quit this many seconds after starting.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Save the main window to this PNG before quitting.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Print the step-timing summary when quitting.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>unknown condition &quot;%1&quot; (use one of %2)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>unknown EMG source &quot;%1&quot; (use simulated, myo or file:PATH)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>unknown language &quot;%1&quot; (use en, fr or de)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>--seed wants a whole number, not &quot;%1&quot;</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>--quit-after wants a positive number of seconds</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>acrl::ui::AboutDialog</name>
    <message>
        <source>About ACRL Studio</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&lt;h2&gt;ACRL Studio %1&lt;/h2&gt;&lt;p&gt;Interactive reinforcement-learning user studies: an actor-critic agent learns to move a simulated Nao robot&apos;s left elbow to mirror the right, from a participant&apos;s EMG control signal and their REWARD and PUNISH presses.&lt;/p&gt;&lt;p&gt;Reproduces Mathewson &amp;amp; Pilarski (2017), &lt;i&gt;Actor-Critic Reinforcement Learning with Simultaneous Human Control and Feedback&lt;/i&gt;.&lt;/p&gt;</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&lt;h3&gt;Built with&lt;/h3&gt;&lt;ul&gt;&lt;li&gt;Qt %1 (Widgets, Bluetooth, SQL): LGPL-3.0&lt;/li&gt;&lt;li&gt;QCustomPlot: GPL-3.0&lt;/li&gt;&lt;li&gt;Simbody: Apache-2.0&lt;/li&gt;&lt;li&gt;Eigen: MPL-2.0&lt;/li&gt;&lt;li&gt;Mesa OSMesa: MIT&lt;/li&gt;&lt;li&gt;SQLite: public domain&lt;/li&gt;&lt;/ul&gt;&lt;h3&gt;Data&lt;/h3&gt;&lt;p&gt;The robot model&apos;s Nao V5 arm values come from the Nao V5 URDF (the ROS nao_description package).&lt;/p&gt;&lt;p&gt;The test suite ships four recordings from the myo-readings-dataset, copyright (c) 2021 Aljaž Frančič, under the MIT licence.&lt;/p&gt;</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>acrl::ui::ArmView</name>
    <message>
        <source>The arm view cannot be drawn: %1</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>acrl::ui::EmgSourcePanel</name>
    <message>
        <source>Simulated participant</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Replay a recording</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Myo armband</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Browse…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Scan</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Connect</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Calibrate</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Disconnect</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Not connected.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>EMG source (conditions C and C+F)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>myo-readings .txt or raw-EMG .csv file</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>EMG recording</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>EMG recordings (*.txt *.csv);;All files (*)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1  %2  (%3 dBm)</source>
        <translation type="unfinished"></translation>
    </message>
    <message numerus="yes">
        <source>%n armband(s) found.</source>
        <translation type="unfinished">
            <numerusform></numerusform>
            <numerusform></numerusform>
        </translation>
    </message>
    <message>
        <source>the Myo panel closed</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Scanning for Myo armbands…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Streaming.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Streaming. Calibrate before a session.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Link lost (%1); reconnecting…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Streaming again: resume the session (F6).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Disconnected; the armband was left as found.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Connecting to %1…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>the Myo was disconnected</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Relax your forearm… 5</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Relax your forearm… %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Flex your wrist and hold… %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Calibrated: rest %1, flexion %2. Ready.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Calibration failed: %1. Try again.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Choose a recording to replay.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cannot replay %1:
%2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Connect the Myo armband first (Scan, then Connect).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Calibrate the Myo armband first (5 s relaxed, then 5 s flexed).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>EMG: simulated participant</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>EMG: recording %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>EMG: Myo not connected</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>streaming</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>reconnecting</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>connecting</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>disconnected</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>EMG: Myo %1, battery %2, %3 Hz, %4 lost, %5</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>unknown</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>acrl::ui::FeedbackPad</name>
    <message>
        <source>REWARD</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>PUNISH</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Reward the robot (+). Shortcut: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Punish the robot (−). Shortcut: %1</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>acrl::ui::LivePlots</name>
    <message>
        <source>angle (rad)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>EMG (0–1)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>reward</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>step</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>target ± threshold</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>target (right elbow)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>learner (left elbow)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>in use</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>ideal</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Myo envelope</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>MDP reward</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>human reward (smeared)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>+ press</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>− press</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>acrl::ui::MainWindow</name>
    <message>
        <source>ACRL Studio</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The condition of the next session</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Ready: press Start (F5) to run a %1 session.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Start</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Start a new session (F5)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Pause</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>S&amp;top</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>End the session early (Shift+F5)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Participant window</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Session</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Quit</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;View</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>S&amp;ettings</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Preferences…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Help</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;About ACRL Studio</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Session</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Condition: </source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cannot start</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>No EMG source is ready.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Still paused</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The EMG source is not back yet: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Stop the session?</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The run will be saved as aborted. Stop it?</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Resume</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Resume the session (F6)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Pause the session (F6)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Paused.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Paused by itself: %1. Resume (F6) once the source is back.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Session complete: saved.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Session stopped: saved as aborted.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Session failed: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>This condition takes no feedback.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Condition: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Step %1/%2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 elapsed, %2 left</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>MAE %1 rad (last window %2)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Feedback: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>EMG: simulated</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>EMG: none</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Saved: %1 steps</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>NOT SAVING: %1 (retrying; nothing is lost)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Preferences</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>REWARD shortcut:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>PUNISH shortcut:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Study database: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Quit during a session?</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The session will be stopped and saved as aborted. Quit?</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>acrl::ui::ParticipantWindow</name>
    <message>
        <source>Robot</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>acrl::ui::SessionController</name>
    <message>
        <source>No condition chosen.</source>
        <translation type="unfinished"></translation>
    </message>
</context>
</TS>

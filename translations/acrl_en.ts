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
    <name>FeedbackKeys</name>
    <message>
        <source>%1 has no key: press one.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 cannot be the %2 key: choose one key, not Esc, Tab or a modifier alone.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>REWARD and PUNISH cannot share %1: neither would record a press. Choose another key for one of them.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 is already the shortcut of &quot;%2&quot;: choose another key for %3.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Click a field and press one key (Ctrl, Alt or Shift may be held with it). The two buttons need different keys, and not one of the application&apos;s shortcuts (%1). Backspace returns a field to its default; Tab moves on; Esc cancels.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>REWARD</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>PUNISH</source>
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
    <name>PowerFigure</name>
    <message>
        <source>MAE</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>EMG error</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>feedback count</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>rewards</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Friedman C, C+F, F</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Wilcoxon %1 vs %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Power of %1 on %2, α = %3</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 (null check)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>participants</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>power (fraction of studies that reject)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>95 % Wilson interval</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>power</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>power %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>α = %1</source>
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
        <source>ACRL Studio cannot start:
%1</source>
        <translation type="unfinished"></translation>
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
        <source>Save the main window (with --review, the review window) to this PNG before quitting.</source>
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
    <message>
        <source>Consent records file (kept apart from the study database).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Open this study database in the review window only.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Override a parameter for this start, e.g. steps=300 (repeatable).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The consent records need a file of their own, not the study database (%1). Give --consent another file, or choose another one in Preferences.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>--set wants KEY=VALUE, not &quot;%1&quot;</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Exit status: 0 done; 1 the application could not start (a database it may not use, say); 2 a usage error; 3 steps of a run could not be saved and were lost (--quit-after on a full disk), as the message on stderr says.
</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>StudyFigures</name>
    <message>
        <source>MAE over time</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>window (%1 steps each)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>MAE per window (rad), mean ± SD</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>threshold %1 rad</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>EMG over one window</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>position k in the window (steps)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>ideal EMG</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Feedback timing over the window</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>target angle (rad)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>target angle</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>MAE (rad)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>EMG error by condition</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>EMG error, mean |EMG − ideal| (0–1)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>presses per run</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>condition</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>median, quartiles, 1.5 IQR</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>simulated run</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>MAE over the last %1 steps of a run</source>
        <translation type="unfinished"></translation>
    </message>
    <message numerus="yes">
        <source>%n participants, a colour each</source>
        <translation>
            <numerusform>%n participant, a colour each</numerusform>
            <numerusform>%n participants, a colour each</numerusform>
        </translation>
    </message>
    <message>
        <source>EMG (0–1), median and IQR over runs</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>EMG (0–1), median and IQR over participants</source>
        <translation type="unfinished"></translation>
    </message>
    <message numerus="yes">
        <source>%1, %n runs</source>
        <translation>
            <numerusform>%1, %n run</numerusform>
            <numerusform>%1, %n runs</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%1, %n participants</source>
        <translation>
            <numerusform>%1, %n participant</numerusform>
            <numerusform>%1, %n participants</numerusform>
        </translation>
    </message>
    <message>
        <source>Feedback timing: window %1 of %2 of the %3 run of %4</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>presses per %1-step bin in a window</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>rewards in this window: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>punishments: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message numerus="yes">
        <source>%1, mean of %n runs</source>
        <translation>
            <numerusform>%1, mean of %n run</numerusform>
            <numerusform>%1, mean of %n runs</numerusform>
        </translation>
    </message>
    <message>
        <source>Feedback by condition: rewards, punishments</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>rewards</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>punishments</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Feedback and MAE across runs</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Feedback and MAE across participants</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>MAE over the last %1 steps (rad)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>n = %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 (%2): ρ = %3, p = %4</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&lt; 0.001</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 (%2): not tested</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>StudyLabels</name>
    <message>
        <source>Simbody physics</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>kinematic ideal servo</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>SweepFigures</name>
    <message>
        <source>MAE against %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>MAE (rad), median and IQR over runs</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Median MAE (rad), %1</source>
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
    <name>acrl::ui::AnalysesPane</name>
    <message>
        <source>Study:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Figures</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Statistics</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>This study cannot be analysed: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The file holds no study to analyse.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Computing…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Computing the analyses…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cannot be analysed</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Drawing…</source>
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
    <name>acrl::ui::ArmbandPage</name>
    <message>
        <source>4. Armband</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>For C and C+F the participant controls the robot with the Myo: in the main window&apos;s EMG source panel, scan, connect, and calibrate (5 s relaxed, then 5 s flexed). Condition F uses simulated EMG and needs no armband.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Not a real participant signal: a simulated or recorded source is for piloting only. Choose the Myo armband for a participant.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Next</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The main window is set to %1, this participant&apos;s first part with their own control, so that its EMG source panel is in use.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Only F is left for this participant: no armband is needed (a practice would need one).</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>acrl::ui::CommentsPage</name>
    <message>
        <source>7. Comments</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The participant&apos;s comments on the study, in their own words (optional). Do not write names.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Save and finish</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Participant&apos;s comments</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>In the participant&apos;s own words; never a name</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>acrl::ui::ConsentDialog</name>
    <message>
        <source>Consent: participant %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Participant: tick each item</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>your full name</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Participant&apos;s name:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>I, the experimenter, confirm that the participant read the form, asked any questions, and gave consent freely.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The name is kept only in the consent file, never with the study data. Form version %1.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Record consent</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>acrl::ui::ConsentPage</name>
    <message>
        <source>3. Consent</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Show the consent form…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Next</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Consent recorded for %1 (form version %2).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>No consent yet for the current form. Show the form to the participant; no run can start without it.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The study&apos;s consent form cannot be read.</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>acrl::ui::DonePage</name>
    <message>
        <source>8. Done</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Thank the participant. Their data is saved under their code.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Next participant</source>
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
        <translation>
            <numerusform>%n armband found.</numerusform>
            <numerusform>%n armbands found.</numerusform>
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
        <source>Relax your forearm… %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Flex your wrist and hold… %1</source>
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
    <message>
        <source>The EMG source is used in C and C+F only: choose one of them as the condition to use the armband or a recording.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Found %1; Connect now, or wait for the scan to list others.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 The session paused itself; once the armband streams again, resume it (F6). Reconnecting…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 Reconnecting…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Streaming again.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 Stop the session (Shift+F5), then connect the armband again.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Calibrated: rest %1, flexion %2 counts, separation d = %3. Ready.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Calibration refused: flexion does not stand out from rest (separation d = %1, at least %2 needed; rest %3, flexion %4 counts). Check that the armband sits snugly on the upper forearm, then calibrate again: relax completely while it says Relax, then flex the wrist firmly and hold.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Not while a session runs: stop it first.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Scanning…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Disconnect the armband first.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>An armband is connected.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Scan first: Connect needs a listed armband.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Calibrating…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Connect the armband first.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>No armband is connected.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Myo armbands found</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The armbands Scan found: choose the participant&apos;s</source>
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
    <name>acrl::ui::FigureCard</name>
    <message>
        <source>Open large</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Save as…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Figure actions</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Open the figure large or save it as PNG, PDF or SVG</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>There is no figure to save.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>PNG image (*.png)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>PDF document (*.pdf)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>SVG drawing (*.svg)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Save figure</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Figure not saved</source>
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
    <message>
        <source>intent μ ± σ</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>intent μ</source>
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
        <source>The study database refused the run:
%1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>S&amp;tudy</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Run a study…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Re&amp;view this database</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Review &amp;another database…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Export to CSV…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The run is paused while you decide. Stopping saves it as aborted, with every step taken so far. Stop it?</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Paused: see the EMG panel.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Ready: set up the EMG source, then press Start (F5) to run a %1 session.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Paused: no EMG for %1 s. Resume (F6) once the armband streams again.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Session stopped, the agent diverged: %1. Saved as diverged.</source>
        <translation type="unfinished"></translation>
    </message>
    <message numerus="yes">
        <source>NOT SAVED: %n step(s) of the last run (%1); kept until you quit, which asks what to do with them</source>
        <translation>
            <numerusform>NOT SAVED: %n step of the last run (%1); kept until you quit, which asks what to do with them</numerusform>
            <numerusform>NOT SAVED: %n steps of the last run (%1); kept until you quit, which asks what to do with them</numerusform>
        </translation>
    </message>
    <message>
        <source>Feedback: %1, budget: %2 left</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Session message</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Note saved at %1 (step %2).</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>acrl::ui::NewStudyDialog</name>
    <message>
        <source>New study</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Name:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Study seed:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>built-in form</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Browse…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Consent form</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Markdown (*.md);;All files (*)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Consent form:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 (the Nao&apos;s forearm, torque-limited)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 (fast, as in batch sweeps)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Arm:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Type a name for the study.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The study seed must be a whole number.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The target: a ghost of the left arm where it should be</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The threshold band around the target</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The agent&apos;s intent and uncertainty: an arc over μ ± σ</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The live plots beside the robot</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The participant&apos;s window shows</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Parameter %1, recorded with every run</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>unlimited</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source> presses per run</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Parameter feedbackBudget: presses beyond it are refused and logged; the participant&apos;s window counts the presses left</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Feedback budget:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Task</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>proportional to the error (the paper&apos;s)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>constant</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Parameter punishment: what the reward gives outside the band, recorded with every run</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Punishment outside the band</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Punishment outside the band:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Parameter constantPunishment: with a constant punishment, the reward outside the band is minus this</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Constant punishment</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Constant punishment:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>two set points (the paper&apos;s)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>several set points in turn</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>fluid, no set points</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Parameter trajectory: how the right arm moves, recorded with every run</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Target motion</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Target motion:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Parameter setPoints: the angles visited in turn, one per half window, in radians, separated by commas (0.35,0.8,1.22)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Set points in radians</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Set points (rad):</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The parameters are refused: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The study&apos;s name in the runner and the review</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The seed of the participants&apos; condition orders and runs</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>A Markdown file; empty for the built-in form</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The simulated arm the participants train</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>acrl::ui::NoteBar</name>
    <message>
        <source>&amp;Note:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Write a &amp;note</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Note for the run&apos;s log, Enter to save</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>A note on the run, stored with its step and time (%1). No names: it is study data. Enter saves it, Esc goes back to the session and keeps the text.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Note on the run</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Stored with the run&apos;s step and time when you press Enter; Esc returns to the session</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>acrl::ui::PartPage</name>
    <message>
        <source>6. Parts</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Show instructions</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Start part</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>complete</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>to do</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>running</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>next</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Part %1: %2 (%3)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Show the instructions of part %1 on the participant&apos;s window, then start it.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Part %1 ended early; its run is saved as aborted. Its instructions are back on the participant&apos;s window: start it again when they are ready.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The instructions are on the participant&apos;s window. Start part %1 when they are ready.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Part %1 done: the participant&apos;s window shows a break. Show the instructions of part %2 when they are ready.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Start part %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Part %1 of %2: %3, %4</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Arm: %1 (the study&apos;s parameters).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Part %1 running: %2 left of %3.</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>acrl::ui::ParticipantPage</name>
    <message>
        <source>2. Participant</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Enrol a new participant, or choose one to resume at their next unfinished part. Participants are known by a generated code only.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Enrol new participant…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Withdraw…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Next</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1   order %2   %3%4</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>, next: part %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>No participant selected.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Selected: %1, withdrawn.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Selected: %1, order %2: every part done.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Selected: %1, order %2, next: part %3.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Participants</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The study&apos;s participants by code: choose one to go on</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>acrl::ui::ParticipantWindow</name>
    <message>
        <source>Robot</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 presses left</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>1 press left</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>No presses left: the feedback budget is spent.</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>acrl::ui::PracticePage</name>
    <message>
        <source>5. Practice (optional)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Run practice</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Run practice again</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Continue</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Skip practice</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>A C+F session of %1 (%2 steps) to get used to the armband and the buttons. It is stored as a practice run and left out of the analyses.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The practice instructions are on the participant&apos;s window.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Practice %1 done. Run it again, or continue.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Practice %1 ended early. Run it again, or continue.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Practice %1 running: %2 left.</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>acrl::ui::PreferencesDialog</name>
    <message>
        <source>the default: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Preferences</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>REWARD key:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>PUNISH key:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Browse…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Study database</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Study databases (*.sqlite *.db)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Study database at start:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>In use now: %1. A change applies from the next start; an empty field opens the default.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The file the next start opens; empty for the default</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The system&apos;s</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Language:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>A change applies from the next start; --language overrides it for one start.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Language</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The language of the windows from the next start; the system&apos;s by default</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>acrl::ui::ReplayPane</name>
    <message>
        <source>Play</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1×</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Run %1 has no logged steps (%2).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>  &lt;b style=&apos;color:#b71c1c&apos;&gt;%1: %2&lt;/b&gt;</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Run %1, %2, %3 steps on the %8 arm. MAE over the last %9 steps %4 rad; EMG error %5; feedback %6; converged at %7.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>never</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>step %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>unrecorded</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>step %1 / %2, %3 s</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Pause</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>target</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>band</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>the agent&apos;s intent</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>plots</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Participant saw: the arms only.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Participant saw: the arms, %1.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>, </source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Step</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Time</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Note</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The run&apos;s notes; click one to go to its step</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Replay speed</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>How many times faster than the run the replay plays</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Replay position</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The step the replay shows; the arrow keys step</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Step %1: %2</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>acrl::ui::ReviewWindow</name>
    <message>
        <source>Review</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;File</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Open database…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Study database</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Study databases (*.sqlite *.db);;All files (*)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Open &amp;recent</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>(none)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Close</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Runs and replay</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 does not exist.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cannot read %1: %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1

The file may be damaged or not a study database.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Review: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Studies: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Parts of %1 cannot be read; the rest is shown.

%2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Run %1: %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message numerus="yes">
        <source>%n run(s).</source>
        <translation>
            <numerusform>%n run.</numerusform>
            <numerusform>%n runs.</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%n problem(s) while reading.</source>
        <translation>
            <numerusform>%n problem while reading.</numerusform>
            <numerusform>%n problems while reading.</numerusform>
        </translation>
    </message>
    <message>
        <source>Run %1 cannot be read: %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message numerus="yes">
        <source>Computing the metrics of %n run(s)…</source>
        <translation>
            <numerusform>Computing the metrics of %n run…</numerusform>
            <numerusform>Computing the metrics of %n runs…</numerusform>
        </translation>
    </message>
    <message>
        <source>Analyses</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>acrl::ui::RunBrowser</name>
    <message>
        <source>Run</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Condition</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Status</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Steps</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>MAE (rad)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>EMG error</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Feedback</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Converged at</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Arm</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The arm the run really ran: simbody (the simulated Nao) or kinematic (the ideal servo)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Participant %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Simulated runs</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Sessions outside a study</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>#%1 (part %2)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>#%1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source> (practice)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>This run did not finish; what was logged is shown.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>unreadable</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>never</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>planned</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>running</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>complete</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>aborted</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>interrupted</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>diverged</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>the application ended during the run</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>stopped by the experimenter at step %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>computing…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>counting…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>diverged at step %1 (%2 is not finite)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Runs</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The database&apos;s runs by study and participant: choose one to replay it</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>acrl::ui::RunnerPage</name>
    <message>
        <source>‹ Back</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Not at this step.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>This is the first step.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Choose a study first, or create one.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Enrol a participant, or choose one from the list, first.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>This participant has withdrawn.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>No valid consent for this study&apos;s form: show the consent form first.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The EMG source is not ready: connect and calibrate the Myo in the main window&apos;s EMG source panel.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>A run is live: wait for it to end, or stop it in the main window.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>No run is live.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Show this part&apos;s instructions to the participant first.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The part before is recorded: it cannot be run again from here.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>This participant&apos;s session is complete.</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>acrl::ui::SessionController</name>
    <message>
        <source>No condition chosen.</source>
        <translation type="unfinished"></translation>
    </message>
    <message numerus="yes">
        <source>The previous run&apos;s last %n step(s) are not saved yet: the study database cannot be written (%1). Free some space, or quit to save them elsewhere.</source>
        <translation>
            <numerusform>The previous run&apos;s last %n step are not saved yet: the study database cannot be written (%1). Free some space, or quit to save them elsewhere.</numerusform>
            <numerusform>The previous run&apos;s last %n steps are not saved yet: the study database cannot be written (%1). Free some space, or quit to save them elsewhere.</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>acrl::ui::SimulatedRuns</name>
    <message>
        <source>Running sim(C+F) and sim(C)…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cancel</source>
        <translation type="unfinished"></translation>
    </message>
    <message numerus="yes">
        <source>Piloting %n simulated participant(s) of %1…</source>
        <translation>
            <numerusform>Piloting %n simulated participant of %1…</numerusform>
            <numerusform>Piloting %n simulated participants of %1…</numerusform>
        </translation>
    </message>
    <message>
        <source>Population file…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Simulated participants</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Population the participants are drawn from:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Population file</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Population files (*.json)</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>acrl::ui::StudioApplication</name>
    <message>
        <source>ACRL Studio</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The parameters cannot be used:
%1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cannot use the parameters (%1):
%2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>defaults</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cannot open the study database %1:
%2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cannot open the consent records %1:
%2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Interrupted runs</source>
        <translation type="unfinished"></translation>
    </message>
    <message numerus="yes">
        <source>%n run(s) ended without being closed (the application stopped during them). They are marked interrupted; their steps up to the last second are kept.</source>
        <translation>
            <numerusform>%n run ended without being closed (the application stopped during them). They are marked interrupted; their steps up to the last second are kept.</numerusform>
            <numerusform>%n runs ended without being closed (the application stopped during them). They are marked interrupted; their steps up to the last second are kept.</numerusform>
        </translation>
    </message>
    <message>
        <source>Export the study database to</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Export</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 already holds files. Replace the export files in it?</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Exported %1 runs and %2 steps to %3.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Stop the run</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Keep running</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>

Participant %1 can resume later at part %2 of 3.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Quit during a run?</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>A run is live; it is paused while you decide. Quitting stops it and saves it as aborted, with every step taken so far.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Quit during a participant&apos;s session?</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Quit ACRL Studio now?</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Close the study runner during a part?</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>A part is live; it is paused while you decide. Closing the study runner stops it and saves it as aborted, with every step taken so far.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The study database cannot be opened for sessions here:
%1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Open for review</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Quit</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Consent records</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>--autostart: the session did not start</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 of its %2 steps, %3 presses, %4 raw EMG samples and %5 notes</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Steps not saved</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Run %1 has ended, but the study database could not take %2:
%3

They are only in memory. Retry once the disk has room, save the whole run to another file, or discard them knowingly.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Retry</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Save to another file…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Discard them</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Don&apos;t quit</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Save the whole run to a new study database</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Study databases (*.sqlite)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The whole run (%1 steps) is saved as run %2 of %3.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Run saved to another file</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The study database marks run %1 aborted, saying where it went.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The study database could not take even the run&apos;s status: it will show run %1 as interrupted when it is next opened.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Run not saved</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cannot save the run to %1:
%2
Nothing was dropped.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>run %1: %2 were not saved and were discarded</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Steps discarded</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Discarded %1 of run %2.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The study database marks the run aborted, naming what was lost.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>run %1: %2 were not saved (%3) and are lost; %4</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>the run is marked aborted, naming what was lost</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>its status could not be written either, so the next start marks it interrupted</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>acrl::ui::StudyPage</name>
    <message>
        <source>1. Study</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Choose the study, or create one. Its parameters are those of the main window, and are locked once the first participant starts.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>New study…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Run simulated conditions…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Next</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 (seed %2, parameters v%3)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Each part: %1 steps of %2 ms (%3). Arm: %4.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>No study yet: create one.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Study</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The study whose participants the runner enrols</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>acrl::ui::StudyRunner</name>
    <message>
        <source>Study runner</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>New study</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Consent form</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Simulated conditions</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Runs of sim(C+F) and of sim(C):</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Enrol participant</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Optional note for the experimenter (for example the session slot).
Never write a name, initials or anything that identifies the person.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Practice</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Part %1 of 3</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Consent</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Move the robot&apos;s left arm with your wrist. When the robot&apos;s right arm goes up, flex your wrist; when it goes down, relax. The robot learns to follow you. The buttons are off in this part.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Move the robot&apos;s left arm with your wrist, as before, and tell it how it is doing: press REWARD when it does well and PUNISH when it does badly.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>This time the robot gets its signal by itself: keep your wrist relaxed. Watch the robot and teach it with the buttons: REWARD when it does well, PUNISH when it does badly.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Well done!</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>This part is over. Take a short break; the experimenter will start the next part when you are ready.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Withdraw participant</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Withdraw %1? All of their runs, steps, presses and EMG will be deleted from the study database. Their consent record is kept with the date of withdrawal.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>This cannot be undone. Type the code %1 to confirm:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Stopped after %1 runs: %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Study database</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>This window has no EMG source panel.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Study: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>   Participant: %1, order %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Practice over</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Thank you!</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Welcome</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The practice is over. The experimenter will tell you what comes next.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>All three parts are done. Thank you for taking part!</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The experimenter will start in a moment.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Participant withdrawn</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Simulated participants</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Simulated participants to pilot first, each through C, C+F and F (0: none):</source>
        <translation type="unfinished"></translation>
    </message>
    <message numerus="yes">
        <source>%n run(s) of simulated participants (%1) stored.</source>
        <translation>
            <numerusform>%n run of simulated participants (%1) stored.</numerusform>
            <numerusform>%n runs of simulated participants (%1) stored.</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>The pilot stopped after %n run(s): %1</source>
        <translation>
            <numerusform>The pilot stopped after %n run: %1</numerusform>
            <numerusform>The pilot stopped after %n runs: %1</numerusform>
        </translation>
    </message>
    <message>
        <source>The simulated conditions were not started.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Pilot cancelled.</source>
        <translation type="unfinished"></translation>
    </message>
    <message numerus="yes">
        <source>%n simulated participant(s) of %1 piloted through C, C+F and F (%2 runs).</source>
        <translation>
            <numerusform>%n simulated participant of %1 piloted through C, C+F and F (%2 runs).</numerusform>
            <numerusform>%n simulated participants of %1 piloted through C, C+F and F (%2 runs).</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%n run(s) of sim(C+F) and sim(C) stored.</source>
        <translation>
            <numerusform>%n run of sim(C+F) and sim(C) stored.</numerusform>
            <numerusform>%n runs of sim(C+F) and sim(C) stored.</numerusform>
        </translation>
    </message>
</context>
</TS>

<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="el_GR">
<context>
    <name>choros::ui::BoundaryLimits</name>
    <message>
        <source>the take has no segmentation to pin against</source>
        <translation>η λήψη δεν έχει τμηματοποίηση για καρφίτσωμα</translation>
    </message>
    <message>
        <source>frame %1 is outside the take (0 to %2)</source>
        <translation>το καρέ %1 είναι έξω από τη λήψη (0 έως %2)</translation>
    </message>
    <message>
        <source>frame %1 lies in the lead-in that is trimmed (frames 0 to %2)</source>
        <translation>το καρέ %1 βρίσκεται στην εισαγωγή που αποκόπτεται (καρέ 0 έως %2)</translation>
    </message>
    <message>
        <source>frame %1 lies in the tail that is trimmed (frames %2 to %3)</source>
        <translation>το καρέ %1 βρίσκεται στην ουρά που αποκόπτεται (καρέ %2 έως %3)</translation>
    </message>
    <message>
        <source>no segmentation into %1 periods of %2 to %3 frames has a boundary at every pinned frame (%4)</source>
        <translation>καμία τμηματοποίηση σε %1 περιόδους των %2 έως %3 καρέ δεν έχει όριο σε κάθε καρφιτσωμένο καρέ (%4)</translation>
    </message>
    <message>
        <source>the pattern before it would be %1 frames, shorter than the shortest period (%2)</source>
        <translation>το μοτίβο πριν από αυτό θα είχε %1 καρέ, λιγότερα από τη μικρότερη περίοδο (%2)</translation>
    </message>
    <message>
        <source>the pattern after it would be %1 frames, shorter than the shortest period (%2)</source>
        <translation>το μοτίβο μετά από αυτό θα είχε %1 καρέ, λιγότερα από τη μικρότερη περίοδο (%2)</translation>
    </message>
    <message>
        <source>the pattern before it would be %1 frames, longer than the longest period (%2)</source>
        <translation>το μοτίβο πριν από αυτό θα είχε %1 καρέ, περισσότερα από τη μεγαλύτερη περίοδο (%2)</translation>
    </message>
    <message>
        <source>the pattern after it would be %1 frames, longer than the longest period (%2)</source>
        <translation>το μοτίβο μετά από αυτό θα είχε %1 καρέ, περισσότερα από τη μεγαλύτερη περίοδο (%2)</translation>
    </message>
</context>
<context>
    <name>choros::ui::ChannelPlot</name>
    <message>
        <source>Stitching: no dance synthesised yet</source>
        <translation>Συρραφή: δεν έχει συντεθεί ακόμη χορός</translation>
    </message>
    <message>
        <source>before stitching A(s)</source>
        <translation>πριν τη συρραφή A(s)</translation>
    </message>
    <message>
        <source>after stitching F(s)</source>
        <translation>μετά τη συρραφή F(s)</translation>
    </message>
    <message>
        <source>frame  (%1 fps)</source>
        <translation>καρέ  (%1 fps)</translation>
    </message>
    <message>
        <source>angle (degrees)</source>
        <translation>γωνία (μοίρες)</translation>
    </message>
    <message>
        <source>%1 seams · largest seam jump beyond the motion, %2 → %3: %4° → %5°</source>
        <translation>%1 ραφές · μεγαλύτερο άλμα ραφής πέρα από την κίνηση, %2 → %3: %4° → %5°</translation>
    </message>
    <message>
        <source>as cut</source>
        <translation>όπως κόπηκε</translation>
    </message>
    <message>
        <source>stitched</source>
        <translation>συρραμμένο</translation>
    </message>
    <message>
        <source>%1 seams</source>
        <translation>%1 ραφές</translation>
    </message>
    <message>
        <source>Joint-angle channel to plot</source>
        <translation>Κανάλι γωνίας άρθρωσης για το διάγραμμα</translation>
    </message>
    <message>
        <source>Drag to zoom into frames, right-click to zoom out</source>
        <translation>Σύρετε για μεγέθυνση σε καρέ, δεξί κλικ για σμίκρυνση</translation>
    </message>
    <message>
        <source>Channel</source>
        <translation>Κανάλι</translation>
    </message>
</context>
<context>
    <name>choros::ui::CharacterController</name>
    <message>
        <source>Loading %1 cancelled</source>
        <translation>Η φόρτωση του %1 ακυρώθηκε</translation>
    </message>
    <message>
        <source>Load Character</source>
        <translation>Φόρτωση χαρακτήρα</translation>
    </message>
    <message>
        <source>GLB (*.glb);;FBX (*.fbx)</source>
        <translation>GLB (*.glb);;FBX (*.fbx)</translation>
    </message>
    <message>
        <source>Export Dance on Character</source>
        <translation>Εξαγωγή χορού στον χαρακτήρα</translation>
    </message>
    <message>
        <source>Load &amp;Character…</source>
        <translation>Φόρτωση &amp;χαρακτήρα…</translation>
    </message>
    <message>
        <source>Show the dance on a rigged character (glTF/GLB, FBX, DAE or BVH)</source>
        <translation>Δείτε τον χορό πάνω σε χαρακτήρα με σκελετό (glTF/GLB, FBX, DAE ή BVH)</translation>
    </message>
    <message>
        <source>&amp;Unload Character</source>
        <translation>Α&amp;φαίρεση χαρακτήρα</translation>
    </message>
    <message>
        <source>Joint &amp;Map…</source>
        <translation>&amp;Αντιστοίχιση αρθρώσεων…</translation>
    </message>
    <message>
        <source>Show and edit which joint of the dance each joint of the character follows</source>
        <translation>Δείτε και αλλάξτε ποια άρθρωση του χορού ακολουθεί κάθε άρθρωση του χαρακτήρα</translation>
    </message>
    <message>
        <source>Export Dance on &amp;Character…</source>
        <translation>Εξαγωγή χορού στον &amp;χαρακτήρα…</translation>
    </message>
    <message>
        <source>Save the clip shown in the viewport, retargeted onto the character, as GLB with the character's mesh, skin and textures</source>
        <translation>Αποθήκευση του κλιπ που εμφανίζεται στην προβολή, μεταφερμένου στον χαρακτήρα, ως GLB με το πλέγμα, το δέρμα και τις υφές του χαρακτήρα</translation>
    </message>
    <message>
        <source>Character &amp;Skeleton</source>
        <translation>&amp;Σκελετός χαρακτήρα</translation>
    </message>
    <message>
        <source>Draw the character's skeleton over its mesh</source>
        <translation>Σχεδίαση του σκελετού του χαρακτήρα πάνω από το πλέγμα του</translation>
    </message>
    <message>
        <source>&amp;Overlay Character</source>
        <translation>&amp;Επικάλυψη χαρακτήρα</translation>
    </message>
    <message>
        <source>Draw the character where the source dancer is, instead of beside it</source>
        <translation>Σχεδίαση του χαρακτήρα εκεί όπου είναι ο χορευτής της πηγής, αντί για δίπλα του</translation>
    </message>
    <message>
        <source>Characters (*.glb *.gltf *.fbx *.dae *.bvh);;glTF (*.glb *.gltf);;FBX (*.fbx);;COLLADA (*.dae);;BVH skeleton (*.bvh);;All files (*)</source>
        <translation>Χαρακτήρες (*.glb *.gltf *.fbx *.dae *.bvh);;glTF (*.glb *.gltf);;FBX (*.fbx);;COLLADA (*.dae);;Σκελετός BVH (*.bvh);;Όλα τα αρχεία (*)</translation>
    </message>
    <message>
        <source>Unload Character</source>
        <translation>Αφαίρεση χαρακτήρα</translation>
    </message>
    <message>
        <source>Character unloaded</source>
        <translation>Ο χαρακτήρας αφαιρέθηκε</translation>
    </message>
    <message>
        <source>Export failed</source>
        <translation>Η εξαγωγή απέτυχε</translation>
    </message>
    <message>
        <source>Exporting %1</source>
        <translation>Εξαγωγή %1</translation>
    </message>
    <message>
        <source>Exported %1</source>
        <translation>Εξήχθη το %1</translation>
    </message>
    <message>
        <source>Cannot load the character</source>
        <translation>Ο χαρακτήρας δεν μπορεί να φορτωθεί</translation>
    </message>
    <message>
        <source>Load Character %1</source>
        <translation>Φόρτωση χαρακτήρα %1</translation>
    </message>
    <message>
        <source>Character %1: %2 joints, %3 triangles</source>
        <translation>Χαρακτήρας %1: %2 αρθρώσεις, %3 τρίγωνα</translation>
    </message>
    <message>
        <source>Stop loading the character</source>
        <translation>Διακοπή της φόρτωσης του χαρακτήρα</translation>
    </message>
</context>
<context>
    <name>choros::ui::CharacterLoader</name>
    <message>
        <source>Loading character %1</source>
        <translation>Φόρτωση χαρακτήρα %1</translation>
    </message>
</context>
<context>
    <name>choros::ui::CharacterRetargeter</name>
    <message>
        <source>Retargeting onto %1</source>
        <translation>Μεταφορά της κίνησης στον χαρακτήρα %1</translation>
    </message>
</context>
<context>
    <name>choros::ui::ClipLoader</name>
    <message>
        <source>Loading %1</source>
        <translation>Φόρτωση του %1</translation>
    </message>
</context>
<context>
    <name>choros::ui::EditController</name>
    <message>
        <source>&amp;Split Pattern at Playhead</source>
        <translation>&amp;Διαίρεση μοτίβου στην κεφαλή</translation>
    </message>
    <message>
        <source>Split the pattern under the playhead in two (manual boundaries)</source>
        <translation>Διαίρεση του μοτίβου κάτω από την κεφαλή στα δύο (χειροκίνητα όρια)</translation>
    </message>
    <message>
        <source>&amp;Merge at Nearest Boundary</source>
        <translation>&amp;Συγχώνευση στο πλησιέστερο όριο</translation>
    </message>
    <message>
        <source>Join the two patterns on both sides of the boundary nearest the playhead</source>
        <translation>Ένωση των δύο μοτίβων εκατέρωθεν του ορίου που είναι πλησιέστερα στην κεφαλή</translation>
    </message>
    <message>
        <source>Move Nearest &amp;Boundary to Playhead</source>
        <translation>Μετακίνηση πλησιέστερου &amp;ορίου στην κεφαλή</translation>
    </message>
    <message>
        <source>Pin the nearest boundary at the playhead and re-optimise the others</source>
        <translation>Καρφίτσωμα του πλησιέστερου ορίου στην κεφαλή και επαναβελτιστοποίηση των υπολοίπων</translation>
    </message>
    <message>
        <source>Move &amp;Only Nearest Boundary to Playhead</source>
        <translation>Μετακίνηση &amp;μόνο του πλησιέστερου ορίου στην κεφαλή</translation>
    </message>
    <message>
        <source>Move just this boundary (Alt-drag): the take's boundaries become manual</source>
        <translation>Μετακίνηση μόνο αυτού του ορίου (Alt-σύρσιμο): τα όρια της λήψης γίνονται χειροκίνητα</translation>
    </message>
    <message>
        <source>&amp;Reset Take to Automatic</source>
        <translation>&amp;Επαναφορά λήψης σε αυτόματη</translation>
    </message>
    <message>
        <source>Drop the take's pins and manual boundaries</source>
        <translation>Αφαίρεση των καρφιτσών και των χειροκίνητων ορίων της λήψης</translation>
    </message>
    <message>
        <source>E&amp;xclude Selected Pattern</source>
        <translation>Ε&amp;ξαίρεση επιλεγμένου μοτίβου</translation>
    </message>
    <message>
        <source>Keep the selected pattern (graph node) out of the dance</source>
        <translation>Το επιλεγμένο μοτίβο (κόμβος του γράφου) μένει έξω από τον χορό</translation>
    </message>
    <message>
        <source>Pin Selected Pattern as &amp;Start</source>
        <translation>Καρφίτσωμα επιλεγμένου μοτίβου ως &amp;αρχικού</translation>
    </message>
    <message>
        <source>The dance starts with the selected pattern</source>
        <translation>Ο χορός αρχίζει με το επιλεγμένο μοτίβο</translation>
    </message>
    <message>
        <source>Pin Selected Pattern at &amp;Walk Position</source>
        <translation>Καρφίτσωμα επιλεγμένου μοτίβου στη &amp;θέση διαδρομής</translation>
    </message>
    <message>
        <source>The walk entry under the playhead must be the selected pattern</source>
        <translation>Η θέση της διαδρομής κάτω από την κεφαλή πρέπει να είναι το επιλεγμένο μοτίβο</translation>
    </message>
    <message>
        <source>Pin Selected Pattern as &amp;Last</source>
        <translation>Καρφίτσωμα επιλεγμένου μοτίβου ως &amp;τελευταίου</translation>
    </message>
    <message>
        <source>The dance ends with the selected pattern</source>
        <translation>Ο χορός τελειώνει με το επιλεγμένο μοτίβο</translation>
    </message>
    <message>
        <source>&amp;Clear Walk Pins</source>
        <translation>&amp;Καθαρισμός καρφιτσών διαδρομής</translation>
    </message>
    <message>
        <source>Unpin the start, the last pattern and every walk position</source>
        <translation>Ξεκαρφίτσωμα της αρχής, του τελευταίου μοτίβου και κάθε θέσης της διαδρομής</translation>
    </message>
    <message>
        <source>&amp;Add Edge from Selected to Playhead Pattern</source>
        <translation>&amp;Προσθήκη ακμής από το επιλεγμένο στο μοτίβο της κεφαλής</translation>
    </message>
    <message>
        <source>Allow the dance to go from the selected pattern to the pattern under the playhead</source>
        <translation>Να επιτρέπεται στον χορό η μετάβαση από το επιλεγμένο μοτίβο στο μοτίβο κάτω από την κεφαλή</translation>
    </message>
    <message>
        <source>Remove &amp;Edge into Playhead Pattern</source>
        <translation>Αφαίρεση &amp;ακμής προς το μοτίβο της κεφαλής</translation>
    </message>
    <message>
        <source>Forbid the transition the dance takes into the pattern under the playhead (or from the selected pattern to it)</source>
        <translation>Απαγόρευση της μετάβασης που κάνει ο χορός προς το μοτίβο κάτω από την κεφαλή (ή από το επιλεγμένο μοτίβο προς αυτό)</translation>
    </message>
    <message>
        <source>The timeline is being updated; drag the boundary again in a moment</source>
        <translation>Το χρονολόγιο ενημερώνεται· σύρετε ξανά το όριο σε λίγο</translation>
    </message>
    <message>
        <source>Only this boundary moves</source>
        <translation>Μετακινείται μόνο αυτό το όριο</translation>
    </message>
    <message>
        <source>Pinned here, the others re-optimised</source>
        <translation>Καρφιτσώθηκε εδώ, τα άλλα βελτιστοποιήθηκαν ξανά</translation>
    </message>
    <message>
        <source>Cannot drop here: %1</source>
        <translation>Δεν μπορεί να αφεθεί εδώ: %1</translation>
    </message>
    <message>
        <source>Only this boundary: %1 f | %2 f</source>
        <translation>Μόνο αυτό το όριο: %1 κ | %2 κ</translation>
    </message>
    <message>
        <source>Pinned here, re-optimising the others…</source>
        <translation>Καρφιτσώθηκε εδώ, νέα βελτιστοποίηση των άλλων…</translation>
    </message>
    <message>
        <source>Boundary %1 not moved: %2</source>
        <translation>Το όριο %1 δεν μετακινήθηκε: %2</translation>
    </message>
    <message>
        <source>Boundary %1 moved to frame %2; the others stay</source>
        <translation>Το όριο %1 μετακινήθηκε στο καρέ %2· τα άλλα μένουν</translation>
    </message>
    <message>
        <source>Boundary %1 pinned at frame %2; the others are re-optimised</source>
        <translation>Το όριο %1 καρφιτσώθηκε στο καρέ %2· τα άλλα βελτιστοποιούνται ξανά</translation>
    </message>
    <message>
        <source>Boundary drag cancelled</source>
        <translation>Το σύρσιμο ορίου ακυρώθηκε</translation>
    </message>
    <message>
        <source>Clear Walk Pins</source>
        <translation>Καθαρισμός καρφιτσών διαδρομής</translation>
    </message>
</context>
<context>
    <name>EditOperations</name>
    <message>
        <source>Change Segmentation Settings</source>
        <translation>Αλλαγή ρυθμίσεων τμηματοποίησης</translation>
    </message>
    <message>
        <source>Change Graph Settings</source>
        <translation>Αλλαγή ρυθμίσεων γράφου</translation>
    </message>
    <message>
        <source>Change Walk Settings</source>
        <translation>Αλλαγή ρυθμίσεων διαδρομής</translation>
    </message>
    <message>
        <source>Change Stitching Settings</source>
        <translation>Αλλαγή ρυθμίσεων συρραφής</translation>
    </message>
    <message>
        <source>Change Output Settings</source>
        <translation>Αλλαγή ρυθμίσεων εξόδου</translation>
    </message>
    <message>
        <source>Change Beat Sync Settings</source>
        <translation>Αλλαγή ρυθμίσεων συγχρονισμού</translation>
    </message>
    <message>
        <source>Change Settings</source>
        <translation>Αλλαγή ρυθμίσεων</translation>
    </message>
    <message>
        <source>Move Only Boundary %1 to Frame %2</source>
        <translation>Μετακίνηση μόνο του ορίου %1 στο καρέ %2</translation>
    </message>
    <message>
        <source>Move Boundary %1 to Frame %2</source>
        <translation>Μετακίνηση ορίου %1 στο καρέ %2</translation>
    </message>
    <message>
        <source>Split Pattern at Frame %1</source>
        <translation>Διαίρεση μοτίβου στο καρέ %1</translation>
    </message>
    <message>
        <source>Merge Patterns at Frame %1</source>
        <translation>Συγχώνευση μοτίβων στο καρέ %1</translation>
    </message>
    <message>
        <source>Reset %1 to Automatic</source>
        <translation>Επαναφορά του %1 σε αυτόματο</translation>
    </message>
    <message>
        <source>Exclude Pattern %1</source>
        <translation>Εξαίρεση μοτίβου %1</translation>
    </message>
    <message>
        <source>Include Pattern %1</source>
        <translation>Συμπερίληψη μοτίβου %1</translation>
    </message>
    <message>
        <source>Add Edge %1 → %2</source>
        <translation>Προσθήκη ακμής %1 → %2</translation>
    </message>
    <message>
        <source>Remove Edge %1 → %2</source>
        <translation>Αφαίρεση ακμής %1 → %2</translation>
    </message>
    <message>
        <source>Pin Start Pattern %1</source>
        <translation>Καρφίτσωμα αρχικού μοτίβου %1</translation>
    </message>
    <message>
        <source>Unpin Start Pattern</source>
        <translation>Ξεκαρφίτσωμα αρχικού μοτίβου</translation>
    </message>
    <message>
        <source>Pin Pattern %1 at Walk Position %2</source>
        <translation>Καρφίτσωμα μοτίβου %1 στη θέση διαδρομής %2</translation>
    </message>
    <message>
        <source>Unpin Walk Position %1</source>
        <translation>Ξεκαρφίτσωμα θέσης διαδρομής %1</translation>
    </message>
    <message>
        <source>Pin Last Pattern %1</source>
        <translation>Καρφίτσωμα τελευταίου μοτίβου %1</translation>
    </message>
    <message>
        <source>Unpin Last Pattern</source>
        <translation>Ξεκαρφίτσωμα τελευταίου μοτίβου</translation>
    </message>
    <message>
        <source>a boundary stays between its neighbours (frames %1 to %2)</source>
        <translation>ένα όριο μένει ανάμεσα στους γείτονές του (καρέ %1 έως %2)</translation>
    </message>
    <message>
        <source>the take is not segmented yet</source>
        <translation>η λήψη δεν έχει τμηματοποιηθεί ακόμη</translation>
    </message>
</context>
<context>
    <name>choros::ui::EnergyPlot</name>
    <message>
        <source>Segmentation energy per consecutive pattern pair; click a bar to select its first pattern</source>
        <translation>Ενέργεια τμηματοποίησης ανά ζεύγος διαδοχικών μοτίβων· κάντε κλικ σε μια μπάρα για να επιλέξετε το πρώτο μοτίβο της</translation>
    </message>
    <message>
        <source>Pair energies: no segmentation yet</source>
        <translation>Ενέργειες ζευγών: δεν υπάρχει ακόμη τμηματοποίηση</translation>
    </message>
    <message>
        <source>take %1</source>
        <translation>λήψη %1</translation>
    </message>
    <message>
        <source>mean %1</source>
        <translation>μέσος όρος %1</translation>
    </message>
    <message>
        <source>consecutive pattern pair</source>
        <translation>ζεύγος διαδοχικών μοτίβων</translation>
    </message>
    <message>
        <source>consecutive pattern pair (its first pattern)</source>
        <translation>ζεύγος διαδοχικών μοτίβων (το πρώτο του μοτίβο)</translation>
    </message>
    <message>
        <source>distance d (deg²)</source>
        <translation>απόσταση d (μοίρες²)</translation>
    </message>
    <message>
        <source>Distance d of consecutive pattern pairs (deg²), E = %1</source>
        <translation>Απόσταση d διαδοχικών ζευγών (μοίρες²), E = %1</translation>
    </message>
</context>
<context>
    <name>choros::ui::ExportController</name>
    <message>
        <source>E&amp;xport Dance…</source>
        <translation>Ε&amp;ξαγωγή χορού…</translation>
    </message>
    <message>
        <source>Write the dance as BVH, glTF or GLB (scale, mesh, frame range); the same bytes as choros-cli synth (%1)</source>
        <translation>Εγγραφή του χορού ως BVH, glTF ή GLB (κλίμακα, πλέγμα, εύρος καρέ)· τα ίδια bytes με το choros-cli synth (%1)</translation>
    </message>
    <message>
        <source>Export Se&amp;gmentation…</source>
        <translation>Εξαγωγή τ&amp;μηματοποίησης…</translation>
    </message>
    <message>
        <source>Write the pattern boundaries of every take as JSON or CSV</source>
        <translation>Εγγραφή των ορίων μοτίβων κάθε λήψης ως JSON ή CSV</translation>
    </message>
    <message>
        <source>Cannot export the dance</source>
        <translation>Αδύνατη η εξαγωγή του χορού</translation>
    </message>
    <message>
        <source>Exporting %1…</source>
        <translation>Εξαγωγή του %1…</translation>
    </message>
    <message>
        <source>Cancel</source>
        <translation>Ακύρωση</translation>
    </message>
    <message>
        <source>Export cancelled</source>
        <translation>Η εξαγωγή ακυρώθηκε</translation>
    </message>
    <message>
        <source>Exported %1</source>
        <translation>Εξήχθη το %1</translation>
    </message>
    <message>
        <source>Cannot export the segmentation</source>
        <translation>Αδύνατη η εξαγωγή της τμηματοποίησης</translation>
    </message>
    <message>
        <source>%1: %2</source>
        <translation>%1: %2</translation>
    </message>
    <message>
        <source>Export Segmentation</source>
        <translation>Εξαγωγή τμηματοποίησης</translation>
    </message>
    <message>
        <source>JSON (*.json);;CSV (*.csv)</source>
        <translation>JSON (*.json);;CSV (*.csv)</translation>
    </message>
</context>
<context>
    <name>choros::ui::ExportDialog</name>
    <message>
        <source>Export Dance</source>
        <translation>Εξαγωγή χορού</translation>
    </message>
    <message>
        <source>Browse…</source>
        <translation>Αναζήτηση…</translation>
    </message>
    <message>
        <source>File:</source>
        <translation>Αρχείο:</translation>
    </message>
    <message>
        <source>BVH (.bvh)</source>
        <translation>BVH (.bvh)</translation>
    </message>
    <message>
        <source>glTF (.gltf + .bin)</source>
        <translation>glTF (.gltf + .bin)</translation>
    </message>
    <message>
        <source>glTF binary (.glb)</source>
        <translation>Δυαδικό glTF (.glb)</translation>
    </message>
    <message>
        <source>Format:</source>
        <translation>Μορφή:</translation>
    </message>
    <message>
        <source>Default</source>
        <translation>Προεπιλογή</translation>
    </message>
    <message>
        <source>Multiplies every length (0.01: centimetres to metres). Default: the format's usual units</source>
        <translation>Πολλαπλασιάζει κάθε μήκος (0,01: εκατοστά σε μέτρα). Προεπιλογή: οι συνήθεις μονάδες της μορφής</translation>
    </message>
    <message>
        <source>Scale:</source>
        <translation>Κλίμακα:</translation>
    </message>
    <message>
        <source>Include a skinned stick-figure mesh</source>
        <translation>Συμπερίληψη πλέγματος ανθρωπάκι με επιδερμίδα</translation>
    </message>
    <message>
        <source>Mesh:</source>
        <translation>Πλέγμα:</translation>
    </message>
    <message>
        <source>Frames:</source>
        <translation>Καρέ:</translation>
    </message>
    <message>
        <source>Export</source>
        <translation>Εξαγωγή</translation>
    </message>
    <message>
        <source>BVH (*.bvh);;glTF (*.gltf);;glTF binary (*.glb)</source>
        <translation>BVH (*.bvh);;glTF (*.gltf);;Δυαδικό glTF (*.glb)</translation>
    </message>
    <message>
        <source>%1 frames, %2 s</source>
        <translation>%1 καρέ, %2 s</translation>
    </message>
</context>
<context>
    <name>choros::ui::FidelityMeter</name>
    <message>
        <source>Measuring the dance</source>
        <translation>Μέτρηση του χορού</translation>
    </message>
</context>
<context>
    <name>choros::ui::FileController</name>
    <message>
        <source>Loading %1 cancelled</source>
        <translation>Η φόρτωση του %1 ακυρώθηκε</translation>
    </message>
    <message>
        <source>&amp;Open…</source>
        <translation>&amp;Άνοιγμα…</translation>
    </message>
    <message>
        <source>Open a project or a take, replacing the current session (%1)</source>
        <translation>Άνοιγμα έργου ή λήψης, αντικαθιστώντας την τρέχουσα συνεδρία (%1)</translation>
    </message>
    <message>
        <source>Open a take, replacing the current ones (%1)</source>
        <translation>Άνοιγμα λήψης που αντικαθιστά τις τρέχουσες (%1)</translation>
    </message>
    <message>
        <source>&amp;Add Take…</source>
        <translation>&amp;Προσθήκη λήψης…</translation>
    </message>
    <message>
        <source>Add another take of the same dancer; all takes feed one graph</source>
        <translation>Προσθήκη άλλης λήψης του ίδιου χορευτή· όλες οι λήψεις τροφοδοτούν έναν γράφο</translation>
    </message>
    <message>
        <source>Open &amp;Sample Dance</source>
        <translation>Άνοιγμα χορού-&amp;δείγματος</translation>
    </message>
    <message>
        <source>The built-in seeded folk dance (16 periods, 3 figures)</source>
        <translation>Ο ενσωματωμένος παραδοσιακός χορός με σπόρο (16 περίοδοι, 3 φιγούρες)</translation>
    </message>
    <message>
        <source>Open &amp;Recent</source>
        <translation>Άνοιγμα &amp;πρόσφατου</translation>
    </message>
    <message>
        <source>Stop loading the take; the document stays as it was</source>
        <translation>Διακοπή της φόρτωσης της λήψης· το έγγραφο μένει όπως ήταν</translation>
    </message>
    <message>
        <source>Motion capture (%1);;All files (*)</source>
        <translation>Καταγραφή κίνησης (%1);;Όλα τα αρχεία (*)</translation>
    </message>
    <message>
        <source>Projects and takes (*.choros %1);;Choros project (*.choros);;</source>
        <translation>Έργα και λήψεις (*.choros %1);;Έργο Choros (*.choros);;</translation>
    </message>
    <message>
        <source>Open</source>
        <translation>Άνοιγμα</translation>
    </message>
    <message>
        <source>Add Takes</source>
        <translation>Προσθήκη λήψεων</translation>
    </message>
    <message>
        <source>Cannot add take</source>
        <translation>Αδύνατη η προσθήκη λήψης</translation>
    </message>
    <message>
        <source>%1 is a Choros project, not a take; open it on its own</source>
        <translation>το %1 είναι έργο Choros, όχι λήψη· ανοίξτε το μόνο του</translation>
    </message>
    <message>
        <source>Cannot open take</source>
        <translation>Αδύνατο το άνοιγμα της λήψης</translation>
    </message>
    <message>
        <source>Loaded %1</source>
        <translation>Φορτώθηκε το %1</translation>
    </message>
    <message>
        <source>Cannot create the sample dance</source>
        <translation>Αδύνατη η δημιουργία του χορού-δείγματος</translation>
    </message>
    <message>
        <source>Built-in sample dance</source>
        <translation>Ενσωματωμένος χορός-δείγμα</translation>
    </message>
    <message>
        <source>Cannot open recent file</source>
        <translation>Αδύνατο το άνοιγμα πρόσφατου αρχείου</translation>
    </message>
    <message>
        <source>%1 no longer exists; it was removed from the recent files</source>
        <translation>το %1 δεν υπάρχει πια· αφαιρέθηκε από τα πρόσφατα αρχεία</translation>
    </message>
    <message>
        <source>(none)</source>
        <translation>(κανένα)</translation>
    </message>
    <message>
        <source>Clear Recent Files</source>
        <translation>Καθαρισμός πρόσφατων αρχείων</translation>
    </message>
</context>
<context>
    <name>choros::ui::GraphView</name>
    <message>
        <source>Motion graph: click a node to select its pattern.
Wheel: zoom, MMB drag: pan, Home: frame all, F: frame selected</source>
        <translation>Γράφος κίνησης: κάντε κλικ σε έναν κόμβο για να επιλέξετε το μοτίβο του.
Ροδέλα: ζουμ, σύρσιμο ΜΚ: μετατόπιση, Home: πλαισίωση όλων, F: πλαισίωση επιλεγμένου</translation>
    </message>
    <message>
        <source>&lt;b&gt;Pattern P%1&lt;/b&gt; &amp;nbsp; take %2, %3 frames&lt;br&gt;in-degree %4, out-degree %5 (cap D = %6)&lt;br&gt;M = %7 traversals, F = %8 revisits (whole walk)</source>
        <translation>&lt;b&gt;Μοτίβο P%1&lt;/b&gt; &amp;nbsp; λήψη %2, %3 καρέ&lt;br&gt;βαθμός εισόδου %4, βαθμός εξόδου %5 (όριο D = %6)&lt;br&gt;M = %7 διελεύσεις, F = %8 επανεπισκέψεις (όλη η διαδρομή)</translation>
    </message>
    <message>
        <source>&lt;br&gt;M = %1, F = %2 at the playhead</source>
        <translation>&lt;br&gt;M = %1, F = %2 στην κεφαλή</translation>
    </message>
    <message>
        <source>&lt;br&gt;&lt;i&gt;excluded from the walk&lt;/i&gt;</source>
        <translation>&lt;br&gt;&lt;i&gt;εξαιρείται από τη διαδρομή&lt;/i&gt;</translation>
    </message>
    <message>
        <source>cost W</source>
        <translation>κόστος W</translation>
    </message>
    <message>
        <source>automatic</source>
        <translation>αυτόματη</translation>
    </message>
    <message>
        <source>user-added</source>
        <translation>προστέθηκε από τον χρήστη</translation>
    </message>
    <message>
        <source>relaxed</source>
        <translation>χαλαρωμένη</translation>
    </message>
    <message>
        <source>traversed</source>
        <translation>διασχισμένη</translation>
    </message>
    <message>
        <source>upcoming</source>
        <translation>επερχόμενη</translation>
    </message>
    <message>
        <source>current</source>
        <translation>τρέχον</translation>
    </message>
</context>
<context>
    <name>choros::ui::HistoryPanel</name>
    <message>
        <source>&lt;Opened&gt;</source>
        <translation>&lt;Άνοιγμα&gt;</translation>
    </message>
    <message>
        <source>Every edit since the take or project was opened; click an entry to go back to it</source>
        <translation>Κάθε αλλαγή από το άνοιγμα της λήψης ή του έργου· κάντε κλικ σε μια καταχώριση για να επιστρέψετε εκεί</translation>
    </message>
</context>
<context>
    <name>choros::ui::Inspector</name>
    <message>
        <source>Segmentation</source>
        <translation>Τμηματοποίηση</translation>
    </message>
    <message>
        <source>Motion graph</source>
        <translation>Γράφος κίνησης</translation>
    </message>
    <message>
        <source>Walk</source>
        <translation>Διαδρομή</translation>
    </message>
    <message>
        <source>Stitching</source>
        <translation>Συρραφή</translation>
    </message>
    <message>
        <source>Output</source>
        <translation>Έξοδος</translation>
    </message>
    <message>
        <source>Beat sync</source>
        <translation>Συγχρονισμός με τον ρυθμό</translation>
    </message>
    <message>
        <source>How each take is cut into motion patterns (one per period)</source>
        <translation>Πώς κόβεται κάθε λήψη σε μοτίβα κίνησης (ένα ανά περίοδο)</translation>
    </message>
    <message>
        <source>Which transitions between patterns the walk may take</source>
        <translation>Ποιες μεταβάσεις μεταξύ μοτίβων μπορεί να πάρει η διαδρομή</translation>
    </message>
    <message>
        <source>The snake walk that orders the patterns of the new dance</source>
        <translation>Η διαδρομή φιδιού που διατάσσει τα μοτίβα του νέου χορού</translation>
    </message>
    <message>
        <source>How the seams between patterns are hidden; away from seams the dance is the recording</source>
        <translation>Πώς κρύβονται οι ραφές ανάμεσα στα μοτίβα· μακριά από τις ραφές ο χορός είναι η ηχογράφηση της κίνησης</translation>
    </message>
    <message>
        <source>Length of the synthesised dance, and how its file carries the travel</source>
        <translation>Διάρκεια του συντιθέμενου χορού και πώς το αρχείο του μεταφέρει τη μετακίνηση</translation>
    </message>
    <message>
        <source>Resample the patterns so the dance follows the music's tempo</source>
        <translation>Επαναδειγματοληψία των μοτίβων ώστε ο χορός να ακολουθεί το τέμπο της μουσικής</translation>
    </message>
    <message>
        <source>Reset the %1 parameters to their defaults</source>
        <translation>Επαναφορά των παραμέτρων %1 στις προεπιλογές</translation>
    </message>
    <message>
        <source>Range: %1 to %2%3</source>
        <translation>Εύρος: %1 έως %2%3</translation>
    </message>
    <message>
        <source>on</source>
        <translation>ενεργό</translation>
    </message>
    <message>
        <source>off</source>
        <translation>ανενεργό</translation>
    </message>
    <message>
        <source>Default: %1</source>
        <translation>Προεπιλογή: %1</translation>
    </message>
    <message>
        <source>Music</source>
        <translation>Μουσική</translation>
    </message>
    <message>
        <source>no music: File &gt; Load Music</source>
        <translation>χωρίς μουσική: Αρχείο &gt; Φόρτωση μουσικής</translation>
    </message>
    <message>
        <source>Audio file whose beats the dance follows</source>
        <translation>Αρχείο ήχου του οποίου τους χτύπους ακολουθεί ο χορός</translation>
    </message>
    <message>
        <source>none</source>
        <translation>κανένα</translation>
    </message>
    <message>
        <source>Choose a music file</source>
        <translation>Επιλογή αρχείου μουσικής</translation>
    </message>
    <message>
        <source>Tempo</source>
        <translation>Τέμπο</translation>
    </message>
    <message>
        <source>The tempo the dance follows and the tracker's estimate</source>
        <translation>Το τέμπο που ακολουθεί ο χορός και η εκτίμηση του ανιχνευτή</translation>
    </message>
    <message>
        <source>no music</source>
        <translation>χωρίς μουσική</translation>
    </message>
    <message>
        <source>Music for beat sync</source>
        <translation>Μουσική για συγχρονισμό</translation>
    </message>
    <message>
        <source>Audio (*.wav *.flac *.ogg *.mp3 *.aiff);;All files (*)</source>
        <translation>Ήχος (*.wav *.flac *.ogg *.mp3 *.aiff);;Όλα τα αρχεία (*)</translation>
    </message>
</context>
<context>
    <name>choros::ui::JointMapDialog</name>
    <message>
        <source>Joint map (*.json)</source>
        <translation>Αντιστοίχιση αρθρώσεων (*.json)</translation>
    </message>
    <message>
        <source>Joint Map</source>
        <translation>Αντιστοίχιση αρθρώσεων</translation>
    </message>
    <message>
        <source>Character joint</source>
        <translation>Άρθρωση χαρακτήρα</translation>
    </message>
    <message>
        <source>Role</source>
        <translation>Ρόλος</translation>
    </message>
    <message>
        <source>Source joint</source>
        <translation>Άρθρωση πηγής</translation>
    </message>
    <message>
        <source>Status</source>
        <translation>Κατάσταση</translation>
    </message>
    <message>
        <source>Load Map…</source>
        <translation>Φόρτωση αντιστοίχισης…</translation>
    </message>
    <message>
        <source>Read a joint map file (the JSON choros-cli --map reads)</source>
        <translation>Ανάγνωση αρχείου αντιστοίχισης αρθρώσεων (το JSON που διαβάζει το choros-cli --map)</translation>
    </message>
    <message>
        <source>Save Map…</source>
        <translation>Αποθήκευση αντιστοίχισης…</translation>
    </message>
    <message>
        <source>Write the map shown as JSON, for choros-cli --map</source>
        <translation>Εγγραφή της αντιστοίχισης που εμφανίζεται ως JSON, για το choros-cli --map</translation>
    </message>
    <message>
        <source>Automatic</source>
        <translation>Αυτόματη</translation>
    </message>
    <message>
        <source>Forget the edits: map the joints by name and structure again</source>
        <translation>Ξεχάστε τις αλλαγές: οι αρθρώσεις αντιστοιχίζονται ξανά από το όνομα και τη δομή</translation>
    </message>
    <message>
        <source>Load Joint Map</source>
        <translation>Φόρτωση αντιστοίχισης αρθρώσεων</translation>
    </message>
    <message>
        <source>Save Joint Map</source>
        <translation>Αποθήκευση αντιστοίχισης αρθρώσεων</translation>
    </message>
    <message>
        <source>Load a character to map its joints.</source>
        <translation>Φορτώστε έναν χαρακτήρα για να αντιστοιχίσετε τις αρθρώσεις του.</translation>
    </message>
    <message>
        <source>Open a take to map its joints.</source>
        <translation>Ανοίξτε μια λήψη για να αντιστοιχίσετε τις αρθρώσεις της.</translation>
    </message>
    <message>
        <source>(none)</source>
        <translation>(κανένα)</translation>
    </message>
    <message>
        <source>mapped</source>
        <translation>αντιστοιχισμένη</translation>
    </message>
    <message>
        <source>unmapped: keeps its rest pose</source>
        <translation>χωρίς αντιστοίχιση: κρατά τη στάση ηρεμίας</translation>
    </message>
    <message>
        <source>The joint of the takes' skeleton that %1 follows</source>
        <translation>Η άρθρωση του σκελετού των λήψεων που ακολουθεί η %1</translation>
    </message>
    <message>
        <source>%1 of %2 deforming joints of %3 mapped from %4 (%5).</source>
        <translation>%1 από %2 αρθρώσεις παραμόρφωσης του %3 αντιστοιχισμένες από το %4 (%5).</translation>
    </message>
    <message>
        <source>edited map</source>
        <translation>επεξεργασμένη αντιστοίχιση</translation>
    </message>
    <message>
        <source>automatic map</source>
        <translation>αυτόματη αντιστοίχιση</translation>
    </message>
    <message>
        <source>Unmapped joints keep their rest pose.</source>
        <translation>Οι αρθρώσεις χωρίς αντιστοίχιση κρατούν τη στάση ηρεμίας τους.</translation>
    </message>
    <message>
        <source>Retargeting failed: %1</source>
        <translation>Η μεταφορά της κίνησης απέτυχε: %1</translation>
    </message>
    <message>
        <source>Unmap %1</source>
        <translation>Αφαίρεση αντιστοίχισης της %1</translation>
    </message>
    <message>
        <source>Map %1 from %2</source>
        <translation>Αντιστοίχιση της %1 από την %2</translation>
    </message>
    <message>
        <source>Cannot load the joint map</source>
        <translation>Η αντιστοίχιση αρθρώσεων δεν μπορεί να φορτωθεί</translation>
    </message>
    <message>
        <source>Load Joint Map %1</source>
        <translation>Φόρτωση αντιστοίχισης αρθρώσεων %1</translation>
    </message>
    <message>
        <source>Joint map %1 loaded</source>
        <translation>Η αντιστοίχιση αρθρώσεων %1 φορτώθηκε</translation>
    </message>
    <message>
        <source>Cannot save the joint map</source>
        <translation>Η αντιστοίχιση αρθρώσεων δεν μπορεί να αποθηκευτεί</translation>
    </message>
    <message>
        <source>Saved %1</source>
        <translation>Αποθηκεύτηκε το %1</translation>
    </message>
    <message>
        <source>Automatic Joint Map</source>
        <translation>Αυτόματη αντιστοίχιση αρθρώσεων</translation>
    </message>
</context>
<context>
    <name>LanguageText</name>
    <message>
        <source>&amp;Language</source>
        <translation>&amp;Γλώσσα</translation>
    </message>
    <message>
        <source>System</source>
        <translation>Σύστημα</translation>
    </message>
</context>
<context>
    <name>choros::ui::MainWindow</name>
    <message>
        <source>Recompute failed</source>
        <translation>Ο επανυπολογισμός απέτυχε</translation>
    </message>
    <message>
        <source>Inspector</source>
        <translation>Επιθεωρητής</translation>
    </message>
    <message>
        <source>Motion Graph</source>
        <translation>Γράφος κίνησης</translation>
    </message>
    <message>
        <source>Plots</source>
        <translation>Διαγράμματα</translation>
    </message>
    <message>
        <source>Timeline</source>
        <translation>Χρονολόγιο</translation>
    </message>
    <message>
        <source>Dance Quality</source>
        <translation>Ποιότητα χορού</translation>
    </message>
    <message>
        <source>History</source>
        <translation>Ιστορικό</translation>
    </message>
    <message>
        <source>About Choros</source>
        <translation>Σχετικά με το Choros</translation>
    </message>
    <message>
        <source>&lt;b&gt;Choros&lt;/b&gt; %1&lt;br&gt;Segments a periodic dance into its patterns and synthesises new seamless dances from them.</source>
        <translation>&lt;b&gt;Choros&lt;/b&gt; %1&lt;br&gt;Τεμαχίζει έναν περιοδικό χορό στα μοτίβα του και συνθέτει από αυτά νέους χορούς χωρίς ραφές.</translation>
    </message>
    <message>
        <source>Test characters: CesiumMan by Cesium, CC BY 4.0; the KayKit Knight by Kay Lousberg, CC0.</source>
        <translation>Χαρακτήρες δοκιμών: CesiumMan από την Cesium, CC BY 4.0· ο Ιππότης του KayKit από τον Kay Lousberg, CC0.</translation>
    </message>
    <message>
        <source>&amp;Undo %1</source>
        <translation>&amp;Αναίρεση %1</translation>
    </message>
    <message>
        <source>&amp;Undo</source>
        <translation>&amp;Αναίρεση</translation>
    </message>
    <message>
        <source>&amp;Redo %1</source>
        <translation>&amp;Επανάληψη %1</translation>
    </message>
    <message>
        <source>&amp;Redo</source>
        <translation>&amp;Επανάληψη</translation>
    </message>
    <message>
        <source>&amp;File</source>
        <translation>&amp;Αρχείο</translation>
    </message>
    <message>
        <source>&amp;Edit</source>
        <translation>&amp;Επεξεργασία</translation>
    </message>
    <message>
        <source>&amp;View</source>
        <translation>&amp;Προβολή</translation>
    </message>
    <message>
        <source>&amp;Camera</source>
        <translation>&amp;Κάμερα</translation>
    </message>
    <message>
        <source>&amp;Panels</source>
        <translation>&amp;Πάνελ</translation>
    </message>
    <message>
        <source>&amp;Playback</source>
        <translation>&amp;Αναπαραγωγή</translation>
    </message>
    <message>
        <source>P&amp;ipeline</source>
        <translation>Δ&amp;ιεργασία</translation>
    </message>
    <message>
        <source>&amp;Help</source>
        <translation>&amp;Βοήθεια</translation>
    </message>
    <message>
        <source>&amp;Quit</source>
        <translation>&amp;Έξοδος</translation>
    </message>
    <message>
        <source>&amp;Recompute All</source>
        <translation>&amp;Επανυπολογισμός όλων</translation>
    </message>
    <message>
        <source>&amp;Cancel</source>
        <translation>&amp;Ακύρωση</translation>
    </message>
    <message>
        <source>&amp;About Choros</source>
        <translation>&amp;Σχετικά με το Choros</translation>
    </message>
    <message>
        <source>Main Tool Bar</source>
        <translation>Κύρια γραμμή εργαλείων</translation>
    </message>
    <message>
        <source>Choros</source>
        <translation>Choros</translation>
    </message>
    <message>
        <source> (+%1 takes)</source>
        <translation> (+%1 λήψεις)</translation>
    </message>
    <message>
        <source>%1 — Choros</source>
        <translation>%1 — Choros</translation>
    </message>
</context>
<context>
    <name>choros::ui::MusicController</name>
    <message>
        <source>Load Music</source>
        <translation>Φόρτωση μουσικής</translation>
    </message>
    <message>
        <source>Audio (*.wav *.flac *.ogg *.oga *.opus *.mp3 *.aiff *.aif);;All files (*)</source>
        <translation>Ήχος (*.wav *.flac *.ogg *.oga *.opus *.mp3 *.aiff *.aif);;Όλα τα αρχεία (*)</translation>
    </message>
    <message>
        <source>Set Downbeat</source>
        <translation>Ορισμός ισχυρού χρόνου</translation>
    </message>
    <message>
        <source>Load &amp;Music…</source>
        <translation>Φόρτωση &amp;μουσικής…</translation>
    </message>
    <message>
        <source>Load a music file: its waveform and beats appear under the timeline, it plays with the dance and the dance follows its beat (%1)</source>
        <translation>Φόρτωση αρχείου μουσικής: η κυματομορφή και οι χτύποι του εμφανίζονται κάτω από τη γραμμή χρόνου, παίζει μαζί με τον χορό και ο χορός ακολουθεί τον ρυθμό του (%1)</translation>
    </message>
    <message>
        <source>Remove Music</source>
        <translation>Αφαίρεση μουσικής</translation>
    </message>
    <message>
        <source>Forget the music: no waveform, no playback, no beat sync</source>
        <translation>Αφαίρεση της μουσικής: χωρίς κυματομορφή, αναπαραγωγή ή συγχρονισμό με τον ρυθμό</translation>
    </message>
    <message>
        <source>Music removed</source>
        <translation>Η μουσική αφαιρέθηκε</translation>
    </message>
    <message>
        <source>Music analysis cancelled</source>
        <translation>Η ανάλυση της μουσικής ακυρώθηκε</translation>
    </message>
    <message>
        <source>Analysing %1</source>
        <translation>Ανάλυση του %1</translation>
    </message>
    <message>
        <source>%1: %2</source>
        <translation>%1: %2</translation>
    </message>
    <message>
        <source>Cannot load the music</source>
        <translation>Αδυναμία φόρτωσης της μουσικής</translation>
    </message>
    <message>
        <source>%1: %2 BPM, %3 beats, %4 s</source>
        <translation>%1: %2 BPM, %3 χτύποι, %4 s</translation>
    </message>
    <message>
        <source>%1 BPM</source>
        <translation>%1 BPM</translation>
    </message>
    <message>
        <source> (estimate %1)</source>
        <translation> (εκτίμηση %1)</translation>
    </message>
    <message>
        <source>, confidence %1%</source>
        <translation>, βεβαιότητα %1%</translation>
    </message>
    <message>
        <source>
%1 beats / pattern, stretch ×%2</source>
        <translation>
%1 χτύποι / μοτίβο, επιμήκυνση ×%2</translation>
    </message>
    <message>
        <source>Stop analysing the music; the previous music stays</source>
        <translation>Διακοπή της ανάλυσης της μουσικής· η προηγούμενη μουσική παραμένει</translation>
    </message>
</context>
<context>
    <name>choros::ui::MusicPlayer</name>
    <message>
        <source>Mute Music</source>
        <translation>Σίγαση μουσικής</translation>
    </message>
    <message>
        <source>Play the dance without its music</source>
        <translation>Αναπαραγωγή του χορού χωρίς τη μουσική του</translation>
    </message>
    <message>
        <source>No audio output device: the dance plays without its music</source>
        <translation>Δεν υπάρχει συσκευή εξόδου ήχου: ο χορός παίζει χωρίς τη μουσική του</translation>
    </message>
    <message>
        <source>Music playback failed (%1): the dance plays silently</source>
        <translation>Η αναπαραγωγή της μουσικής απέτυχε (%1): ο χορός παίζει χωρίς ήχο</translation>
    </message>
</context>
<context>
    <name>choros::ui::MusicTrack</name>
    <message>
        <source>Music: click to scrub, wheel to zoom like the timeline,
right-click a beat to make it the downbeat</source>
        <translation>Μουσική: κλικ για μετακίνηση, ροδέλα για μεγέθυνση όπως στη γραμμή χρόνου,
δεξί κλικ σε χτύπο για να γίνει ο ισχυρός χρόνος</translation>
    </message>
    <message>
        <source>%1 BPM</source>
        <translation>%1 BPM</translation>
    </message>
    <message>
        <source>Make Beat %1 (%2 s) the Downbeat</source>
        <translation>Ο χτύπος %1 (%2 s) ως ισχυρός χρόνος</translation>
    </message>
</context>
<context>
    <name>choros::ui::PlaybackController</name>
    <message>
        <source>Play / Pause</source>
        <translation>Αναπαραγωγή / Παύση</translation>
    </message>
    <message>
        <source>Shuttle Backward</source>
        <translation>Γρήγορα πίσω</translation>
    </message>
    <message>
        <source>Pause</source>
        <translation>Παύση</translation>
    </message>
    <message>
        <source>Shuttle Forward</source>
        <translation>Γρήγορα μπροστά</translation>
    </message>
    <message>
        <source>Previous Frame</source>
        <translation>Προηγούμενο καρέ</translation>
    </message>
    <message>
        <source>Next Frame</source>
        <translation>Επόμενο καρέ</translation>
    </message>
    <message>
        <source>Go to Start</source>
        <translation>Μετάβαση στην αρχή</translation>
    </message>
    <message>
        <source>Go to End</source>
        <translation>Μετάβαση στο τέλος</translation>
    </message>
    <message>
        <source>Previous Pattern Boundary</source>
        <translation>Προηγούμενο όριο μοτίβου</translation>
    </message>
    <message>
        <source>Next Pattern Boundary</source>
        <translation>Επόμενο όριο μοτίβου</translation>
    </message>
    <message>
        <source>Loop Playback</source>
        <translation>Αναπαραγωγή σε βρόχο</translation>
    </message>
</context>
<context>
    <name>choros::ui::PlotsView</name>
    <message>
        <source>Spectrum</source>
        <translation>Φάσμα</translation>
    </message>
    <message>
        <source>FFT amplitude of the current take; pick another peak to change p</source>
        <translation>Πλάτος FFT της τρέχουσας λήψης· διαλέξτε άλλη κορυφή για να αλλάξει το p</translation>
    </message>
    <message>
        <source>Stitching</source>
        <translation>Συρραφή</translation>
    </message>
    <message>
        <source>A joint angle before and after the stitching filter, seams dashed</source>
        <translation>Μια γωνία άρθρωσης πριν και μετά το φίλτρο συρραφής, οι ραφές διακεκομμένες</translation>
    </message>
    <message>
        <source>Pair energy</source>
        <translation>Ενέργεια ζεύγους</translation>
    </message>
    <message>
        <source>Distance between consecutive patterns of the segmentation</source>
        <translation>Απόσταση διαδοχικών μοτίβων της τμηματοποίησης</translation>
    </message>
</context>
<context>
    <name>choros::ui::ProjectController</name>
    <message>
        <source>Choros project (*.choros)</source>
        <translation>Έργο Choros (*.choros)</translation>
    </message>
    <message>
        <source>Loading %1 cancelled</source>
        <translation>Η φόρτωση του %1 ακυρώθηκε</translation>
    </message>
    <message>
        <source>Save Project</source>
        <translation>Αποθήκευση έργου</translation>
    </message>
    <message>
        <source>Open Project</source>
        <translation>Άνοιγμα έργου</translation>
    </message>
    <message>
        <source>Unsaved Changes</source>
        <translation>Μη αποθηκευμένες αλλαγές</translation>
    </message>
    <message>
        <source>Save the changes to the project first?</source>
        <translation>Να αποθηκευτούν πρώτα οι αλλαγές του έργου;</translation>
    </message>
    <message>
        <source>&amp;New Project</source>
        <translation>&amp;Νέο έργο</translation>
    </message>
    <message>
        <source>Open &amp;Project…</source>
        <translation>Άνοιγμα έ&amp;ργου…</translation>
    </message>
    <message>
        <source>&amp;Save Project</source>
        <translation>&amp;Αποθήκευση έργου</translation>
    </message>
    <message>
        <source>Save Project &amp;As…</source>
        <translation>Αποθήκευση έργου &amp;ως…</translation>
    </message>
    <message>
        <source>Close the takes and start an empty project</source>
        <translation>Κλείσιμο των λήψεων και έναρξη κενού έργου</translation>
    </message>
    <message>
        <source>Open a .choros project: takes, settings, edits and pins</source>
        <translation>Άνοιγμα έργου .choros: λήψεις, ρυθμίσεις, αλλαγές και καρφίτσες</translation>
    </message>
    <message>
        <source>Stop opening the project; the document stays as it was</source>
        <translation>Διακοπή του ανοίγματος του έργου· το έγγραφο μένει όπως ήταν</translation>
    </message>
    <message>
        <source>New project</source>
        <translation>Νέο έργο</translation>
    </message>
    <message>
        <source>Cannot save the project</source>
        <translation>Αδύνατη η αποθήκευση του έργου</translation>
    </message>
    <message>
        <source>There is nothing to save: open a take first.</source>
        <translation>Δεν υπάρχει τίποτα για αποθήκευση: ανοίξτε πρώτα μια λήψη.</translation>
    </message>
    <message>
        <source>Saved %1</source>
        <translation>Αποθηκεύτηκε το %1</translation>
    </message>
    <message>
        <source>Autosave failed: %1</source>
        <translation>Η αυτόματη αποθήκευση απέτυχε: %1</translation>
    </message>
    <message>
        <source>Restore Unsaved Changes?</source>
        <translation>Επαναφορά μη αποθηκευμένων αλλαγών;</translation>
    </message>
    <message>
        <source>Choros found changes that were not saved (autosaved %1). Restore them?</source>
        <translation>Το Choros βρήκε αλλαγές που δεν αποθηκεύτηκαν (αυτόματη αποθήκευση %1). Να επανέλθουν;</translation>
    </message>
    <message>
        <source>Cannot restore the unsaved changes</source>
        <translation>Αδύνατη η επαναφορά των μη αποθηκευμένων αλλαγών</translation>
    </message>
    <message>
        <source>Restored unsaved changes</source>
        <translation>Επανήλθαν οι μη αποθηκευμένες αλλαγές</translation>
    </message>
    <message>
        <source>%1; %2</source>
        <translation>%1· %2</translation>
    </message>
    <message>
        <source>Cannot open the project</source>
        <translation>Αδύνατο το άνοιγμα του έργου</translation>
    </message>
    <message>
        <source>Opened %1</source>
        <translation>Άνοιξε το %1</translation>
    </message>
    <message>
        <source>Where is %1?</source>
        <translation>Πού βρίσκεται το %1;</translation>
    </message>
    <message>
        <source>%1: take '%2' was not found.</source>
        <translation>%1: η λήψη '%2' δεν βρέθηκε.</translation>
    </message>
    <message>
        <source>Where is the music %1?</source>
        <translation>Πού βρίσκεται η μουσική %1;</translation>
    </message>
    <message>
        <source>the music %1 was not found and is left out</source>
        <translation>η μουσική %1 δεν βρέθηκε και παραλείπεται</translation>
    </message>
</context>
<context>
    <name>choros::ui::ProjectLoader</name>
    <message>
        <source>Loading %1</source>
        <translation>Φόρτωση του %1</translation>
    </message>
</context>
<context>
    <name>QObject</name>
    <message>
        <source>No OpenGL context could be created.</source>
        <translation>Δεν ήταν δυνατή η δημιουργία περιβάλλοντος OpenGL.</translation>
    </message>
    <message>
        <source>OpenGL 3.3 is required; the system offers %1.%2.</source>
        <translation>Απαιτείται OpenGL 3.3· το σύστημα προσφέρει %1.%2.</translation>
    </message>
    <message>
        <source>The OpenGL context cannot be made current.</source>
        <translation>Το περιβάλλον OpenGL δεν μπορεί να ενεργοποιηθεί.</translation>
    </message>
    <message>
        <source>A BVH skeleton has no mesh: its skeleton is shown.</source>
        <translation>Ένας σκελετός BVH δεν έχει πλέγμα: εμφανίζεται ο σκελετός του.</translation>
    </message>
    <message>
        <source>%1: its skeleton is shown.</source>
        <translation>%1: εμφανίζεται ο σκελετός του.</translation>
    </message>
</context>
<context>
    <name>choros::ui::QualityBinding</name>
    <message>
        <source>Jump to &amp;Worst Seam</source>
        <translation>Μετάβαση στη &amp;χειρότερη ραφή</translation>
    </message>
    <message>
        <source>Move the playhead to the roughest seam of the dance (%1)</source>
        <translation>Μετακίνηση της κεφαλής στην τραχύτερη ραφή του χορού (%1)</translation>
    </message>
</context>
<context>
    <name>choros::ui::QualityPanel</name>
    <message>
        <source>Joints moved</source>
        <translation>Μετατόπιση αρθρώσεων</translation>
    </message>
    <message>
        <source>Joints moved away from seams</source>
        <translation>Μετατόπιση μακριά από ραφές</translation>
    </message>
    <message>
        <source>Lean change</source>
        <translation>Αλλαγή κλίσης</translation>
    </message>
    <message>
        <source>Lean change (95%)</source>
        <translation>Αλλαγή κλίσης (95%)</translation>
    </message>
    <message>
        <source>Foot sliding</source>
        <translation>Γλίστρημα ποδιών</translation>
    </message>
    <message>
        <source>Planted frames</source>
        <translation>Καρέ με πατημένο πόδι</translation>
    </message>
    <message>
        <source>Seam speed</source>
        <translation>Ταχύτητα στις ραφές</translation>
    </message>
    <message>
        <source>Seam acceleration</source>
        <translation>Επιτάχυνση στις ραφές</translation>
    </message>
    <message>
        <source>Knee speed</source>
        <translation>Ταχύτητα γονάτων</translation>
    </message>
    <message>
        <source>Largest joint deviation from the recorded pose each frame was copied from, root-relative and heading-aligned, median frame, in % of body height</source>
        <translation>Μέγιστη απόκλιση άρθρωσης από την καταγεγραμμένη στάση από την οποία αντιγράφηκε κάθε καρέ, ως προς τη ρίζα και ευθυγραμμισμένη στην κατεύθυνση, διάμεσο καρέ, σε % του ύψους του σώματος</translation>
    </message>
    <message>
        <source>The same deviation, 95th percentile of the frames more than 0.3 s from any seam: there the dance should be the recording</source>
        <translation>Η ίδια απόκλιση, 95ο εκατοστημόριο των καρέ που απέχουν πάνω από 0,3 s από κάθε ραφή: εκεί ο χορός πρέπει να είναι η καταγραφή</translation>
    </message>
    <message>
        <source>Change of body lean (root to head against up) from the recorded frame, median</source>
        <translation>Αλλαγή της κλίσης του σώματος (ρίζα προς κεφάλι ως προς την κατακόρυφο) από το καταγεγραμμένο καρέ, διάμεσος</translation>
    </message>
    <message>
        <source>Change of body lean from the recorded frame, 95th percentile</source>
        <translation>Αλλαγή της κλίσης του σώματος από το καταγεγραμμένο καρέ, 95ο εκατοστημόριο</translation>
    </message>
    <message>
        <source>Mean horizontal speed of a foot on the floor, dance over recording (1× = as the recording)</source>
        <translation>Μέση οριζόντια ταχύτητα ενός ποδιού στο πάτωμα, χορός προς καταγραφή (1× = όσο η καταγραφή)</translation>
    </message>
    <message>
        <source>Share of frames with a foot on the floor, dance over recording</source>
        <translation>Ποσοστό καρέ με πόδι στο πάτωμα, χορός προς καταγραφή</translation>
    </message>
    <message>
        <source>99.5th percentile of joint speed near seams over the recording's</source>
        <translation>99,5ο εκατοστημόριο της ταχύτητας των αρθρώσεων κοντά στις ραφές προς εκείνο της καταγραφής</translation>
    </message>
    <message>
        <source>99.5th percentile of joint acceleration near seams over the recording's</source>
        <translation>99,5ο εκατοστημόριο της επιτάχυνσης των αρθρώσεων κοντά στις ραφές προς εκείνο της καταγραφής</translation>
    </message>
    <message>
        <source>99.5th percentile of knee angular speed over the recording's</source>
        <translation>99,5ο εκατοστημόριο της γωνιακής ταχύτητας των γονάτων προς εκείνο της καταγραφής</translation>
    </message>
    <message>
        <source>%1×</source>
        <translation>%1×</translation>
    </message>
    <message>
        <source>%1 % of body height</source>
        <translation>%1 % του ύψους σώματος</translation>
    </message>
    <message>
        <source>%1°</source>
        <translation>%1°</translation>
    </message>
    <message>
        <source>No dance yet.</source>
        <translation>Δεν υπάρχει ακόμη χορός.</translation>
    </message>
    <message>
        <source>Measuring the dance…</source>
        <translation>Μέτρηση του χορού…</translation>
    </message>
    <message>
        <source>All %1 seams as smooth as the recording.</source>
        <translation>Και οι %1 ραφές ομαλές όσο και η καταγραφή.</translation>
    </message>
    <message>
        <source>%1 of %2 seams rougher than the recording (red on the timeline).</source>
        <translation>%1 από %2 ραφές τραχύτερες από την καταγραφή (κόκκινες στο χρονολόγιο).</translation>
    </message>
    <message>
        <source>Jump to Worst Seam</source>
        <translation>Μετάβαση στη χειρότερη ραφή</translation>
    </message>
</context>
<context>
    <name>choros::ui::RecomputeController</name>
    <message>
        <source>Pipeline finished</source>
        <translation>Η διεργασία ολοκληρώθηκε</translation>
    </message>
    <message>
        <source>Dance synthesised: %1 frames</source>
        <translation>Ο χορός συντέθηκε: %1 καρέ</translation>
    </message>
    <message>
        <source>Recompute failed: %1</source>
        <translation>Ο επανυπολογισμός απέτυχε: %1</translation>
    </message>
    <message>
        <source>Recompute cancelled</source>
        <translation>Ο επανυπολογισμός ακυρώθηκε</translation>
    </message>
</context>
<context>
    <name>SettingTable</name>
    <message>
        <source>Number of periods p of each take. Auto uses the FFT peak and the p-1/p/p+1 rule; setting it clears the period length.</source>
        <translation>Πλήθος περιόδων p κάθε λήψης. Το Αυτόματο χρησιμοποιεί την κορυφή FFT και τον κανόνα p-1/p/p+1· ο ορισμός του καθαρίζει τη διάρκεια περιόδου.</translation>
    </message>
    <message>
        <source>Periods p</source>
        <translation>Περίοδοι p</translation>
    </message>
    <message>
        <source>Auto</source>
        <translation>Αυτόματο</translation>
    </message>
    <message>
        <source>s</source>
        <translation>s</translation>
    </message>
    <message>
        <source>Nominal period length; p follows from the take length. Setting it clears the period count.</source>
        <translation>Ονομαστική διάρκεια περιόδου· το p προκύπτει από τη διάρκεια της λήψης. Ο ορισμός της καθαρίζει το πλήθος περιόδων.</translation>
    </message>
    <message>
        <source>Period length</source>
        <translation>Διάρκεια περιόδου</translation>
    </message>
    <message>
        <source>%</source>
        <translation>%</translation>
    </message>
    <message>
        <source>delta: segment lengths may deviate this much from the nominal period</source>
        <translation>delta: πόσο μπορούν να αποκλίνουν οι διάρκειες τμημάτων από την ονομαστική περίοδο</translation>
    </message>
    <message>
        <source>Tolerance</source>
        <translation>Ανοχή</translation>
    </message>
    <message>
        <source>Resample-MSE (exact)</source>
        <translation>Resample-MSE (ακριβές)</translation>
    </message>
    <message>
        <source>Lag-MSE (fast preview)</source>
        <translation>Lag-MSE (γρήγορη προεπισκόπηση)</translation>
    </message>
    <message>
        <source>Distance between consecutive segments. Lag-MSE is a fast approximation for live previews.</source>
        <translation>Απόσταση διαδοχικών τμημάτων. Το Lag-MSE είναι γρήγορη προσέγγιση για ζωντανή προεπισκόπηση.</translation>
    </message>
    <message>
        <source>Distance</source>
        <translation>Απόσταση</translation>
    </message>
    <message>
        <source>Let the first period start, and the last end, anywhere within one period of where the dance starts and ends (instead of exactly there)</source>
        <translation>Η πρώτη περίοδος μπορεί να αρχίζει, και η τελευταία να τελειώνει, οπουδήποτε μέσα σε μία περίοδο από εκεί όπου αρχίζει και τελειώνει ο χορός (αντί για ακριβώς εκεί)</translation>
    </message>
    <message>
        <source>Free start</source>
        <translation>Ελεύθερη αρχή</translation>
    </message>
    <message>
        <source>Ends float</source>
        <translation>Ελεύθερα άκρα</translation>
    </message>
    <message>
        <source>× median</source>
        <translation>× διάμεσος</translation>
    </message>
    <message>
        <source>Where the dancer moves slower than this fraction of the take's median speed at the start and end of the take, that is lead-in and tail, never a period. Lower it to keep a slow start; 0 = off (the whole take is danced).</source>
        <translation>Όπου ο χορευτής κινείται πιο αργά από αυτό το κλάσμα της διάμεσης ταχύτητας της λήψης στην αρχή και στο τέλος της, εκεί είναι εισαγωγή και ουρά, ποτέ περίοδος. Μειώστε το για να κρατήσετε μια αργή αρχή· 0 = ανενεργό (χορεύεται όλη η λήψη).</translation>
    </message>
    <message>
        <source>Lead-in speed</source>
        <translation>Ταχύτητα εισαγωγής</translation>
    </message>
    <message>
        <source>Off</source>
        <translation>Ανενεργή</translation>
    </message>
    <message>
        <source>Shortest period the FFT search considers</source>
        <translation>Η μικρότερη περίοδος που εξετάζει η αναζήτηση FFT</translation>
    </message>
    <message>
        <source>Min period</source>
        <translation>Ελάχιστη περίοδος</translation>
    </message>
    <message>
        <source>Longest period the FFT search considers</source>
        <translation>Η μεγαλύτερη περίοδος που εξετάζει η αναζήτηση FFT</translation>
    </message>
    <message>
        <source>Max period</source>
        <translation>Μέγιστη περίοδος</translation>
    </message>
    <message>
        <source>Step anchoring: how strongly consecutive periods must start with the feet in the same state (same foot lifting or planted). 0 = off: boundaries follow the whole-body pose only. Loosely periodic step dances (salsa) get more consistent starts at about 0.15; use it with Free start, without which their seams get rougher.</source>
        <translation>Αγκύρωση βημάτων: πόσο αυστηρά οι διαδοχικές περίοδοι πρέπει να ξεκινούν με τα πόδια στην ίδια κατάσταση (το ίδιο πόδι να σηκώνεται ή να πατά). 0 = ανενεργή: τα όρια ακολουθούν μόνο τη στάση όλου του σώματος. Οι χαλαρά περιοδικοί χοροί με βήματα (σάλσα) αποκτούν πιο συνεπείς αρχές γύρω στο 0,15· χρησιμοποιήστε την μαζί με την ελεύθερη αρχή, χωρίς την οποία οι ραφές τους γίνονται τραχύτερες.</translation>
    </message>
    <message>
        <source>Step anchoring</source>
        <translation>Αγκύρωση βημάτων</translation>
    </message>
    <message>
        <source>D: cap on the in- and out-degree of every node while the cheapest edges are inserted</source>
        <translation>D: όριο στον βαθμό εισόδου και εξόδου κάθε κόμβου κατά την εισαγωγή των φθηνότερων ακμών</translation>
    </message>
    <message>
        <source>Max degree D</source>
        <translation>Μέγιστος βαθμός D</translation>
    </message>
    <message>
        <source>k_min: keep inserting edges until every node has at least this many successors (1 = stop at strong connectivity)</source>
        <translation>k_min: συνέχιση της εισαγωγής ακμών μέχρι κάθε κόμβος να έχει τουλάχιστον τόσους διαδόχους (1 = διακοπή στην ισχυρή συνεκτικότητα)</translation>
    </message>
    <message>
        <source>Min out-degree</source>
        <translation>Ελάχιστος βαθμός εξόδου</translation>
    </message>
    <message>
        <source>Remove the root yaw before comparing poses, so a figure may follow one danced facing elsewhere</source>
        <translation>Αφαίρεση της περιστροφής της ρίζας πριν από τη σύγκριση στάσεων, ώστε μια φιγούρα να μπορεί να ακολουθήσει άλλη που χορεύτηκε με άλλη κατεύθυνση</translation>
    </message>
    <message>
        <source>Heading</source>
        <translation>Κατεύθυνση</translation>
    </message>
    <message>
        <source>Ignore facing direction</source>
        <translation>Αγνόηση της κατεύθυνσης</translation>
    </message>
    <message>
        <source>Chooses the start pattern (unless one is set) and breaks ties in seeded-random mode</source>
        <translation>Επιλέγει το αρχικό μοτίβο (αν δεν έχει οριστεί) και λύνει τις ισοπαλίες στην τυχαία λειτουργία</translation>
    </message>
    <message>
        <source>Seed</source>
        <translation>Σπόρος</translation>
    </message>
    <message>
        <source>Pattern the dance starts with</source>
        <translation>Το μοτίβο με το οποίο αρχίζει ο χορός</translation>
    </message>
    <message>
        <source>Start pattern</source>
        <translation>Αρχικό μοτίβο</translation>
    </message>
    <message>
        <source>Pinned, else from seed</source>
        <translation>Καρφιτσωμένο ή από σπόρο</translation>
    </message>
    <message>
        <source>Cheapest transition</source>
        <translation>Φθηνότερη μετάβαση</translation>
    </message>
    <message>
        <source>Seeded random</source>
        <translation>Τυχαία με σπόρο</translation>
    </message>
    <message>
        <source>Equal snake scores: take the cheapest transition, or a seeded random one</source>
        <translation>Ίσες βαθμολογίες φιδιού: η φθηνότερη μετάβαση ή μια τυχαία με σπόρο</translation>
    </message>
    <message>
        <source>Tie-break</source>
        <translation>Λύση ισοπαλίας</translation>
    </message>
    <message>
        <source>A seamless loop: the walk returns to its first pattern through an edge of the graph and the last frame flows into the first; the length is rounded to whole patterns when no closed walk lasts exactly as long</source>
        <translation>Συνεχής βρόχος: η διαδρομή επιστρέφει στο πρώτο της μοτίβο μέσω μιας ακμής του γράφου και το τελευταίο καρέ ρέει στο πρώτο· η διάρκεια στρογγυλεύεται σε ολόκληρα μοτίβα όταν καμία κλειστή διαδρομή δεν διαρκεί ακριβώς τόσο</translation>
    </message>
    <message>
        <source>Loop</source>
        <translation>Βρόχος</translation>
    </message>
    <message>
        <source>Seamless loop</source>
        <translation>Συνεχής βρόχος</translation>
    </message>
    <message>
        <source>Inertialization</source>
        <translation>Αδρανειακή</translation>
    </message>
    <message>
        <source>Raised cosine</source>
        <translation>Υψωμένο συνημίτονο</translation>
    </message>
    <message>
        <source>Euler low-pass</source>
        <translation>Χαμηλοπερατό Euler</translation>
    </message>
    <message>
        <source>Seam transition. Inertialization: a short transition on rotations around each seam only. Raised cosine: a blend of every channel. Euler low-pass: the blend, then the paper's filter per Euler channel over the whole dance (tilts turning dancers; for comparison).</source>
        <translation>Μετάβαση ραφής. Αδρανειακή: σύντομη μετάβαση στις περιστροφές μόνο γύρω από κάθε ραφή. Υψωμένο συνημίτονο: ανάμειξη κάθε καναλιού. Χαμηλοπερατό Euler: η ανάμειξη και μετά το φίλτρο της δημοσίευσης ανά κανάλι Euler σε όλο τον χορό (γέρνει τους χορευτές που στρίβουν· για σύγκριση).</translation>
    </message>
    <message>
        <source>Transition</source>
        <translation>Μετάβαση</translation>
    </message>
    <message>
        <source>Longest time a transition takes on either side of a seam (shorter where the poses agree)</source>
        <translation>Ο μέγιστος χρόνος μιας μετάβασης σε κάθε πλευρά της ραφής (λιγότερος όπου οι στάσεις συμφωνούν)</translation>
    </message>
    <message>
        <source>Transition length</source>
        <translation>Διάρκεια μετάβασης</translation>
    </message>
    <message>
        <source>Hold each foot where the recording plants it while the transitions move the legs (two-bone leg IK)</source>
        <translation>Κάθε πόδι μένει εκεί όπου το πατά η ηχογράφηση ενώ οι μεταβάσεις κινούν τα πόδια (αντίστροφη κινηματική δύο οστών)</translation>
    </message>
    <message>
        <source>Feet</source>
        <translation>Πόδια</translation>
    </message>
    <message>
        <source>Keep planted feet planted</source>
        <translation>Τα πατημένα πόδια μένουν πατημένα</translation>
    </message>
    <message>
        <source>For noisy (markerless) input: the paper's FFT low-pass over the whole dance, on rotations, then foot locking</source>
        <translation>Για θορυβώδη είσοδο (χωρίς δείκτες): το χαμηλοπερατό FFT της δημοσίευσης σε όλο τον χορό, στις περιστροφές, και μετά κλείδωμα ποδιών</translation>
    </message>
    <message>
        <source>Filter</source>
        <translation>Φίλτρο</translation>
    </message>
    <message>
        <source>Denoise</source>
        <translation>Αποθορυβοποίηση</translation>
    </message>
    <message>
        <source>Hz</source>
        <translation>Hz</translation>
    </message>
    <message>
        <source>Denoising cutoff for the root orientation (paper: 10% of the spectrum)</source>
        <translation>Συχνότητα αποκοπής αποθορυβοποίησης για τον προσανατολισμό της ρίζας (δημοσίευση: 10% του φάσματος)</translation>
    </message>
    <message>
        <source>Root turn cutoff</source>
        <translation>Αποκοπή στροφής ρίζας</translation>
    </message>
    <message>
        <source>Denoising cutoff for the root position</source>
        <translation>Συχνότητα αποκοπής αποθορυβοποίησης για τη θέση της ρίζας</translation>
    </message>
    <message>
        <source>Root path cutoff</source>
        <translation>Αποκοπή διαδρομής ρίζας</translation>
    </message>
    <message>
        <source>Denoising cutoff for every other joint (paper: 20%)</source>
        <translation>Συχνότητα αποκοπής αποθορυβοποίησης για κάθε άλλη άρθρωση (δημοσίευση: 20%)</translation>
    </message>
    <message>
        <source>Joint cutoff</source>
        <translation>Αποκοπή αρθρώσεων</translation>
    </message>
    <message>
        <source>Keep the horizontal root position fixed</source>
        <translation>Σταθερή οριζόντια θέση της ρίζας</translation>
    </message>
    <message>
        <source>Root</source>
        <translation>Ρίζα</translation>
    </message>
    <message>
        <source>Dance in place</source>
        <translation>Χορός επί τόπου</translation>
    </message>
    <message>
        <source>On the hips</source>
        <translation>Στη λεκάνη</translation>
    </message>
    <message>
        <source>In place</source>
        <translation>Επί τόπου</translation>
    </message>
    <message>
        <source>Root bone</source>
        <translation>Οστό ρίζας</translation>
    </message>
    <message>
        <source>How the written dance carries its travel: on the hips, in place (the hips keep their first horizontal position, height and heading kept), or on a root bone at the floor that carries the horizontal motion and heading (Unreal/Unity)</source>
        <translation>Πώς μεταφέρει ο γραμμένος χορός τη μετακίνησή του: στη λεκάνη, επί τόπου (η λεκάνη κρατά την πρώτη οριζόντια θέση της, με το ύψος και τον προσανατολισμό να διατηρούνται) ή σε οστό ρίζας στο δάπεδο που φέρει την οριζόντια κίνηση και τον προσανατολισμό (Unreal/Unity)</translation>
    </message>
    <message>
        <source>Root motion</source>
        <translation>Κίνηση ρίζας</translation>
    </message>
    <message>
        <source>frames</source>
        <translation>καρέ</translation>
    </message>
    <message>
        <source>Length of the new dance; the walk stops once it is reached. Auto = as long as all takes together.</source>
        <translation>Διάρκεια του νέου χορού· η διαδρομή σταματά μόλις τη φτάσει. Αυτόματο = όσο όλες οι λήψεις μαζί.</translation>
    </message>
    <message>
        <source>in frames</source>
        <translation>σε καρέ</translation>
    </message>
    <message>
        <source>Length</source>
        <translation>Διάρκεια</translation>
    </message>
    <message>
        <source>Lay the pattern seams on the music's beat grid; off keeps the music for playback only</source>
        <translation>Οι ραφές των μοτίβων πέφτουν στο πλέγμα χτύπων της μουσικής· ανενεργό κρατά τη μουσική μόνο για αναπαραγωγή</translation>
    </message>
    <message>
        <source>Sync</source>
        <translation>Συγχρονισμός</translation>
    </message>
    <message>
        <source>Follow the beat</source>
        <translation>Ακολούθηση του ρυθμού</translation>
    </message>
    <message>
        <source>BPM</source>
        <translation>BPM</translation>
    </message>
    <message>
        <source>Tempo to follow instead of the tracked one (20-400 BPM); the beats are tracked again at this tempo</source>
        <translation>Τέμπο που ακολουθείται αντί του ανιχνευμένου (20-400 BPM)· οι χτύποι ανιχνεύονται ξανά σε αυτό το τέμπο</translation>
    </message>
    <message>
        <source>Override</source>
        <translation>Παράκαμψη</translation>
    </message>
    <message>
        <source>Detected</source>
        <translation>Ανιχνεύθηκε</translation>
    </message>
    <message>
        <source>×2 (double)</source>
        <translation>×2 (διπλό)</translation>
    </message>
    <message>
        <source>×½ (half)</source>
        <translation>×½ (μισό)</translation>
    </message>
    <message>
        <source>Correct a tempo tracked at half or double speed</source>
        <translation>Διόρθωση τέμπο που ανιχνεύθηκε στη μισή ή τη διπλή ταχύτητα</translation>
    </message>
    <message>
        <source>Octave</source>
        <translation>Οκτάβα</translation>
    </message>
    <message>
        <source>Constant tempo</source>
        <translation>Σταθερό τέμπο</translation>
    </message>
    <message>
        <source>Beat-locked</source>
        <translation>Κλειδωμένο στους χτύπους</translation>
    </message>
    <message>
        <source>Constant tempo: a regular grid at the BPM. Beat-locked: each pattern spans tracked beats, following tempo changes</source>
        <translation>Σταθερό τέμπο: κανονικό πλέγμα στα BPM. Κλείδωμα στους χτύπους: κάθε μοτίβο καλύπτει ανιχνευμένους χτύπους και ακολουθεί τις αλλαγές τέμπο</translation>
    </message>
    <message>
        <source>Mode</source>
        <translation>Λειτουργία</translation>
    </message>
    <message>
        <source>Beats one pattern spans; Auto picks the value that stretches the motion least</source>
        <translation>Χτύποι που καλύπτει ένα μοτίβο· το Αυτόματο διαλέγει την τιμή που τεντώνει λιγότερο την κίνηση</translation>
    </message>
    <message>
        <source>Beats / pattern</source>
        <translation>Χτύποι / μοτίβο</translation>
    </message>
    <message>
        <source>Music time where a pattern starts; Auto: the constant grid whose phase fits the tracked beats best</source>
        <translation>Χρόνος της μουσικής όπου ξεκινά ένα μοτίβο· Αυτόματο: το σταθερό πλέγμα του οποίου η φάση ταιριάζει καλύτερα στους ανιχνευμένους χτύπους</translation>
    </message>
    <message>
        <source>Downbeat</source>
        <translation>Ισχυρός χρόνος</translation>
    </message>
</context>
<context>
    <name>choros::ui::SpectrumPlot</name>
    <message>
        <source>Spectrum: no take analysed yet</source>
        <translation>Φάσμα: δεν έχει αναλυθεί ακόμη λήψη</translation>
    </message>
    <message>
        <source>amplitude A(k)</source>
        <translation>πλάτος A(k)</translation>
    </message>
    <message>
        <source>alternative peaks (click to use)</source>
        <translation>εναλλακτικές κορυφές (κλικ για χρήση)</translation>
    </message>
    <message>
        <source>chosen p</source>
        <translation>επιλεγμένο p</translation>
    </message>
    <message>
        <source>cycles in the take (p)</source>
        <translation>κύκλοι στη λήψη (p)</translation>
    </message>
    <message>
        <source>period</source>
        <translation>περίοδος</translation>
    </message>
    <message>
        <source>amplitude</source>
        <translation>πλάτος</translation>
    </message>
    <message>
        <source>p = %1 periods, period %2 s</source>
        <translation>p = %1 περίοδοι, περίοδος %2 s</translation>
    </message>
    <message>
        <source>FFT amplitude of the take. Click a marked peak to segment the take into that many periods.</source>
        <translation>Πλάτος FFT της λήψης. Κάντε κλικ σε μια σημειωμένη κορυφή για να τμηματοποιηθεί η λήψη σε τόσες περιόδους.</translation>
    </message>
    <message>
        <source>p set by hand; the tallest peak is p = %1</source>
        <translation>p ορισμένο με το χέρι· η ψηλότερη κορυφή είναι p = %1</translation>
    </message>
    <message>
        <source>tallest peak p = %1, but a shorter period repeats as well (autocorrelation)</source>
        <translation>ψηλότερη κορυφή p = %1, αλλά μικρότερη περίοδος επαναλαμβάνεται εξίσου (αυτοσυσχέτιση)</translation>
    </message>
    <message>
        <source>spectrum peak p = %1; the segmentation fits p = %2 better</source>
        <translation>κορυφή φάσματος p = %1· η τμηματοποίηση ταιριάζει καλύτερα με p = %2</translation>
    </message>
</context>
<context>
    <name>choros::ui::TaskStatusWidget</name>
    <message>
        <source>Stop the running recompute; the last result stays on screen</source>
        <translation>Διακοπή του τρέχοντος επανυπολογισμού· το τελευταίο αποτέλεσμα μένει στην οθόνη</translation>
    </message>
    <message>
        <source>Cancel</source>
        <translation>Ακύρωση</translation>
    </message>
</context>
<context>
    <name>choros::ui::TimelineView</name>
    <message>
        <source>%1 f · %2 s</source>
        <translation>%1 κ · %2 s</translation>
    </message>
    <message>
        <source>%1  %2 s</source>
        <translation>%1  %2 s</translation>
    </message>
    <message>
        <source>Timeline: click the ruler to scrub, click a pattern to select it.
Drag a boundary to pin it there and re-optimise the others,
Alt+drag to move only that boundary, Escape cancels the drag.
Wheel: zoom, Ctrl+Wheel: scroll, Alt+Wheel: step, Home: view all,
Up/Down: previous/next pattern boundary</source>
        <translation>Χρονολόγιο: κάντε κλικ στον χάρακα για κύλιση, κλικ σε ένα μοτίβο για επιλογή.
Σύρετε ένα όριο για να το καρφιτσώσετε εκεί και να βελτιστοποιηθούν ξανά τα άλλα,
Alt+σύρσιμο μετακινεί μόνο αυτό το όριο, το Escape ακυρώνει το σύρσιμο.
Ροδέλα: ζουμ, Ctrl+Ροδέλα: κύλιση, Alt+Ροδέλα: βήμα, Home: προβολή όλων,
Πάνω/Κάτω: προηγούμενο/επόμενο όριο μοτίβου</translation>
    </message>
    <message>
        <source>Seam at frame %1: rougher than the recording</source>
        <translation>Ραφή στο καρέ %1: τραχύτερη από την καταγραφή</translation>
    </message>
    <message>
        <source>Seam at frame %1: as smooth as the recording</source>
        <translation>Ραφή στο καρέ %1: ομαλή όσο και η καταγραφή</translation>
    </message>
    <message>
        <source>Pose jump: %1× the recording's 99.5th percentile</source>
        <translation>Άλμα στάσης: %1× το 99,5ο εκατοστημόριο της καταγραφής</translation>
    </message>
    <message>
        <source>Peak acceleration: %1× the recording's 99.5th percentile</source>
        <translation>Μέγιστη επιτάχυνση: %1× το 99,5ο εκατοστημόριο της καταγραφής</translation>
    </message>
    <message>
        <source>Foot sliding: %1× the recording's</source>
        <translation>Γλίστρημα ποδιών: %1× της καταγραφής</translation>
    </message>
    <message>
        <source>Left foot planted at frame %1</source>
        <translation>Αριστερό πόδι πατημένο στο καρέ %1</translation>
    </message>
    <message>
        <source>Left foot in the air at frame %1</source>
        <translation>Αριστερό πόδι στον αέρα στο καρέ %1</translation>
    </message>
    <message>
        <source>Right foot planted at frame %1</source>
        <translation>Δεξί πόδι πατημένο στο καρέ %1</translation>
    </message>
    <message>
        <source>Right foot in the air at frame %1</source>
        <translation>Δεξί πόδι στον αέρα στο καρέ %1</translation>
    </message>
    <message>
        <source>Dance</source>
        <translation>Χορός</translation>
    </message>
    <message>
        <source>%1 seams</source>
        <translation>%1 ραφές</translation>
    </message>
    <message>
        <source>%1 patterns</source>
        <translation>%1 μοτίβα</translation>
    </message>
    <message>
        <source>L</source>
        <translation>Α</translation>
    </message>
    <message>
        <source>R</source>
        <translation>Δ</translation>
    </message>
    <message>
        <source>%1 fps</source>
        <translation>%1 fps</translation>
    </message>
    <message>
        <source>Frame %1 (%2%3) · %4 s</source>
        <translation>Καρέ %1 (%2%3) · %4 s</translation>
    </message>
    <message>
        <source>Only this boundary</source>
        <translation>Μόνο αυτό το όριο</translation>
    </message>
    <message>
        <source>Pin, re-optimise others</source>
        <translation>Καρφίτσωμα, νέα βελτιστοποίηση των άλλων</translation>
    </message>
    <message>
        <source>lead-in</source>
        <translation>εισαγωγή</translation>
    </message>
    <message>
        <source>tail</source>
        <translation>ουρά</translation>
    </message>
</context>
<context>
    <name>choros::ui::TransportBar</name>
    <message>
        <source>%1 / %2 s</source>
        <translation>%1 / %2 s</translation>
    </message>
    <message>
        <source>Current frame (Left/Right step, Shift+Left/Right start/end, Up/Down pattern boundaries, Alt+wheel in the viewport scrubs)</source>
        <translation>Τρέχον καρέ (Αριστερά/Δεξιά βήμα, Shift+Αριστερά/Δεξιά αρχή/τέλος, Πάνω/Κάτω όρια μοτίβων, Alt+ροδέλα στην προβολή για κύλιση)</translation>
    </message>
    <message>
        <source>Current frame (0-based)</source>
        <translation>Τρέχον καρέ (από το 0)</translation>
    </message>
    <message>
        <source>Playback speed (J/K/L shuttle multiplies it)</source>
        <translation>Ταχύτητα αναπαραγωγής (το J/K/L την πολλαπλασιάζει)</translation>
    </message>
    <message>
        <source>Shuttle rate</source>
        <translation>Ρυθμός κύλισης</translation>
    </message>
</context>
<context>
    <name>choros::ui::ViewController</name>
    <message>
        <source>Source &amp;Take</source>
        <translation>Αρχική &amp;λήψη</translation>
    </message>
    <message>
        <source>Show the captured take</source>
        <translation>Προβολή της καταγεγραμμένης λήψης</translation>
    </message>
    <message>
        <source>Synthesised &amp;Dance</source>
        <translation>Συντεθειμένος &amp;χορός</translation>
    </message>
    <message>
        <source>Show the synthesised dance</source>
        <translation>Προβολή του συντεθειμένου χορού</translation>
    </message>
    <message>
        <source>&amp;Follow Root</source>
        <translation>&amp;Ακολούθηση ρίζας</translation>
    </message>
    <message>
        <source>Camera travels with the dancer</source>
        <translation>Η κάμερα ταξιδεύει με τον χορευτή</translation>
    </message>
    <message>
        <source>Root &amp;Trajectory</source>
        <translation>&amp;Τροχιά ρίζας</translation>
    </message>
    <message>
        <source>Show the path of the root on the ground</source>
        <translation>Προβολή της διαδρομής της ρίζας στο έδαφος</translation>
    </message>
    <message>
        <source>&amp;Maya Navigation (Alt+LMB/MMB/RMB)</source>
        <translation>&amp;Πλοήγηση Maya (Alt+ΑΚ/ΜΚ/ΔΚ)</translation>
    </message>
    <message>
        <source>Alt+LMB orbit, Alt+MMB pan, Alt+RMB zoom instead of Blender's MMB, Shift+MMB, wheel</source>
        <translation>Alt+ΑΚ περιστροφή, Alt+ΜΚ μετατόπιση, Alt+ΔΚ ζουμ αντί για ΜΚ, Shift+ΜΚ, ροδέλα του Blender</translation>
    </message>
    <message>
        <source>Current take</source>
        <translation>Τρέχουσα λήψη</translation>
    </message>
</context>
<context>
    <name>choros::ui::Viewport</name>
    <message>
        <source>Frame Selected</source>
        <translation>Πλαισίωση επιλεγμένου</translation>
    </message>
    <message>
        <source>Frame All</source>
        <translation>Πλαισίωση όλων</translation>
    </message>
    <message>
        <source>Front View</source>
        <translation>Πρόσοψη</translation>
    </message>
    <message>
        <source>Back View</source>
        <translation>Πίσω όψη</translation>
    </message>
    <message>
        <source>Side View</source>
        <translation>Πλάγια όψη</translation>
    </message>
    <message>
        <source>Other Side View</source>
        <translation>Άλλη πλάγια όψη</translation>
    </message>
    <message>
        <source>Top View</source>
        <translation>Κάτοψη</translation>
    </message>
    <message>
        <source>No OpenGL context could be created.</source>
        <translation>Δεν ήταν δυνατή η δημιουργία περιβάλλοντος OpenGL.</translation>
    </message>
    <message>
        <source>The OpenGL context cannot be made current.</source>
        <translation>Το περιβάλλον OpenGL δεν μπορεί να ενεργοποιηθεί.</translation>
    </message>
    <message>
        <source>The OpenGL framebuffer cannot be created.</source>
        <translation>Δεν ήταν δυνατή η δημιουργία του framebuffer OpenGL.</translation>
    </message>
    <message>
        <source>The 3D view cannot be drawn</source>
        <translation>Η τρισδιάστατη προβολή δεν μπορεί να σχεδιαστεί</translation>
    </message>
    <message>
        <source>Synthesised dance</source>
        <translation>Συντεθειμένος χορός</translation>
    </message>
    <message>
        <source>Pattern %1</source>
        <translation>Μοτίβο %1</translation>
    </message>
    <message>
        <source>Pattern –</source>
        <translation>Μοτίβο –</translation>
    </message>
    <message>
        <source>Frame %1 / %2</source>
        <translation>Καρέ %1 / %2</translation>
    </message>
    <message>
        <source>%1 s · %2 fps</source>
        <translation>%1 s · %2 fps</translation>
    </message>
    <message>
        <source>No take loaded</source>
        <translation>Δεν έχει φορτωθεί λήψη</translation>
    </message>
    <message>
        <source>Open a BVH file (Ctrl+O) or drop one onto the window.</source>
        <translation>Ανοίξτε ένα αρχείο BVH (Ctrl+O) ή αφήστε ένα πάνω στο παράθυρο.</translation>
    </message>
    <message>
        <source>MMB orbit · Shift+MMB pan · Wheel zoom · F frame · Home all</source>
        <translation>ΜΚ περιστροφή · Shift+ΜΚ μετατόπιση · Ροδέλα ζουμ · F πλαισίωση · Home όλα</translation>
    </message>
    <message>
        <source>Alt+LMB orbit · Alt+MMB pan · Alt+RMB zoom · F frame · Home all</source>
        <translation>Alt+ΑΚ περιστροφή · Alt+ΜΚ μετατόπιση · Alt+ΔΚ ζουμ · F πλαισίωση · Home όλα</translation>
    </message>
    <message>
        <source>Following root</source>
        <translation>Ακολούθηση ρίζας</translation>
    </message>
    <message>
        <source>%1 · dancing</source>
        <translation>%1 · χορεύει</translation>
    </message>
    <message>
        <source>%1 · rest pose</source>
        <translation>%1 · στάση ηρεμίας</translation>
    </message>
</context>
<context>
    <name>choros::ui::ViewportMessage</name>
    <message>
        <source>The 3D view is unavailable</source>
        <translation>Η τρισδιάστατη προβολή δεν είναι διαθέσιμη</translation>
    </message>
    <message>
        <source>Everything else works; run on a display with OpenGL 3.3 to see the dancer.</source>
        <translation>Όλα τα άλλα λειτουργούν· εκτελέστε σε οθόνη με OpenGL 3.3 για να δείτε τον χορευτή.</translation>
    </message>
</context>
<context>
    <name>choros::ui::Commands</name>
    <message>
        <source>Add Take %1</source>
        <translation>Προσθήκη λήψης %1</translation>
    </message>
</context>
</TS>
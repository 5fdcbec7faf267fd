format: mllm-search.scenario/1
id: hospital-none-09
title: A cleaner on a terminal clean in the ICU after a discharge
environment: hospital
schedule_type: none
start_time: "13:10"
time_limit_min: 45
robot_start: {region: recovery_ward}
query: >-
  Find the cleaner Joy Mwangi, a woman in a lilac uniform with yellow gloves and a face shield,
  and tell her that the Exam Rooms need an urgent clean after she finishes her current job.
target:
  name: Joy Mwangi
  appearance: {role: cleaner, clothing: lilac uniform, accessories: [yellow gloves, face shield]}
  itinerary:
    - {region: staff_lounge, from: "12:00", to: "12:40", activity: lunch, near: table}
    - {region: icu, from: "12:48", to: "14:00", activity: terminal clean of bed 2, near: bed}
    - {region: staff_lounge, from: "14:05", to: "14:20", activity: restocking supplies, near: kitchen counter}
database:
  - "Facilities ticket 12:40: ICU bed 2 discharged, terminal clean needed (about 60 minutes), assigned to Joy Mwangi."
  - "Facilities ticket 12:55: spill in the Main Lobby, assigned to Peter Novak."
  - "Facilities rota: cleaners' lunch 12:00-12:40 in the Staff Lounge."
  - "Recovery Ward: new curtains fitted in bay 2."
distractors:
  - name: Peter Novak
    appearance: {role: cleaner, clothing: lilac uniform, accessories: [yellow gloves]}
    itinerary:
      - {region: main_lobby, from: "12:58", to: "13:40", activity: cleaning up the spill, near: chair}
  - name: Nurse Grace Lin
    appearance: {role: nurse, clothing: light blue scrubs, accessories: [face mask]}
    itinerary:
      - {region: icu, from: "07:00", to: "15:00", activity: ICU charge nurse, near: monitor}
  - name: Mrs. Ada Nwosu
    appearance: {role: patient, clothing: hospital gown, accessories: [oxygen mask]}
    itinerary:
      - {region: icu, from: "06:00", to: "18:00", activity: in bed 1, near: bed}
rationale: >-
  No schedule. The 12:40 ticket assigns Joy Mwangi a one-hour terminal clean of ICU bed 2, so at
  13:10 the ICU is most likely; the Main Lobby (the other ticket, assigned to Peter Novak, a
  look-alike cleaner without a face shield) and the Staff Lounge (lunch, already over) are
  the other candidates.
